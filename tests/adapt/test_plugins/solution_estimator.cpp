// A plug-in estimator for the adaptive-loop test: it declares the `solution` key that `rebay run`
// fills with the path of estimator_input.vtu, checks that the file is a VTU holding the sensors, and
// returns the uniform size `h` (so the test can tell the plug-in's field made the next mesh).
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <rebay/plugin_api.hpp>

namespace {

rebay::SizeFieldPtr make(const rebay::ParamTable& p, const rebay::SizeFieldContext&, const rebay::SizeFieldRegistry&) {
  std::ifstream in(p.get_string("solution"), std::ios::binary);
  if (!in) p.fail("solution", "cannot open " + p.get_string("solution"));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  for (const char* array : {"Name=\"mach\"", "Name=\"density\"", "Name=\"entropy\""})
    if (text.find(array) == std::string::npos) p.fail("solution", std::string("the file lacks ") + array);
  return std::make_shared<rebay::UniformSizeField>(p.get_positive("h"));
}

void register_providers(rebay::SizeFieldRegistry& registry) {
  registry.add({"solution_uniform", "a uniform size, after checking the solution file (test)",
                {rebay::ParamSpec::required_param("solution", rebay::ParamType::String, "estimator_input.vtu"),
                 rebay::ParamSpec::required_param("h", rebay::ParamType::Double, "the size")},
                make});
}

}  // namespace

REBAY_PLUGIN(register_providers)
