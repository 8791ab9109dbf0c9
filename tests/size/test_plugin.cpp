// Plug-ins: the example in examples/custom_estimator_plugin built out of tree against the installed
// package, loaded and evaluated; and the loader's refusals, each naming the case key and the file.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mesh/domain.hpp"
#include "pipeline/mesh_case.hpp"
#include "plugin/plugin_loader.hpp"
#include "size/registry.hpp"
#include "size/register_size_fields.hpp"
#include "test_scratch.hpp"

namespace rebay {
namespace {

namespace fs = std::filesystem;

fs::path log_path() {
  static const fs::path path = testing::scratch_path("plugin", ".log");
  return path;
}

// Runs a shell command with its output in log_path(); returns its status.
int run(const std::string& command) {
  return std::system((command + " > \"" + log_path().string() + "\" 2>&1").c_str());
}

std::string log_text() {
  std::ifstream in(log_path());
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string plugin_error(const std::string& file, const ParamTable* where_override = nullptr) {
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  ParamTable t("size", {"case.toml", 30, 1});
  t.set("type", "plugin").set("file", file, {"case.toml", 31, 8});
  try {
    registry.create(where_override ? *where_override : t, context);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Plugin, ExampleBuiltOutOfTreeAgainstTheInstalledPackage) {
  const fs::path work = testing::scratch_directory("plugin");
  const std::string cmake = std::string("\"") + REBAY_CMAKE_COMMAND + "\"";
  const fs::path prefix = work / "prefix", build = work / "build";
  ASSERT_EQ(run(cmake + " --install \"" REBAY_BUILD_DIR "\" --prefix \"" + prefix.string() +
                "\" --component rebay_dev"),
            0)
      << log_text();
  EXPECT_TRUE(fs::exists(prefix / "include/rebay/plugin_api.hpp"));
  EXPECT_TRUE(fs::exists(prefix / "lib/cmake/rebay/rebayConfig.cmake"));
  ASSERT_EQ(run(cmake + " -S \"" REBAY_SOURCE_DIR "/examples/custom_estimator_plugin\" -B \"" +
                build.string() + "\" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=\"" +
                prefix.string() + "\""),
            0)
      << log_text();
  ASSERT_EQ(run(cmake + " --build \"" + build.string() + "\""), 0) << log_text();
  const fs::path library = build / "libcustom_estimator.so";
  ASSERT_TRUE(fs::exists(library));

  // Through the `plugin` provider, as a case file names it.
  SizeFieldRegistry registry;
  register_builtin_size_fields(registry);
  SizeFieldContext context;
  context.base_dir = build;
  context.domain_box = Box2{Vec2(-1, -1), Vec2(1, 1)};
  ParamTable params;
  params.set("centre", std::vector<double>{0.1, -0.2})
      .set("radius", 0.5)
      .set("width", 0.1)
      .set("h_near", 0.01)
      .set("h_far", 0.1);
  ParamTable t("size");
  t.set("type", "plugin").set("file", "libcustom_estimator.so").set("provider", "ring_refinement");
  t.set("params", params).set("gradation", 0.0);
  const SizeFieldPtr field = registry.create(t, context);
  for (const Vec2& x : {Vec2(0.6, -0.2), Vec2(0.1, -0.2), Vec2(0.3, 0.4), Vec2(-0.9, 0.9)}) {
    const double s = ((x - Vec2(0.1, -0.2)).norm() - 0.5) / 0.1;
    EXPECT_NEAR(field->size(x), 0.1 + (0.01 - 0.1) * std::exp(-s * s), 1e-15) << x.transpose();
  }
  EXPECT_EQ(field->name(), "ring_refinement");

  // And a domain meshed with it through the meshing pipeline (the case file's [size] table).
  Domain domain;
  domain.loops.push_back(make_rectangle("box", Vec2(-1, -1), Vec2(1, 1), {"farfield"}));
  ParamTable coarse = params;
  coarse.set("h_near", 0.03).set("h_far", 0.15);
  ParamTable mesh_size("size");
  mesh_size.set("type", "plugin").set("file", "libcustom_estimator.so").set("params", coarse);
  const MeshedDomain meshed = mesh_domain(domain, mesh_size, build, MesherOptions{}, 5e7);
  EXPECT_GT(meshed.mesh2.num_triangles(), 500);
  EXPECT_GT(meshed.quality.edge_ratio_within, 0.8);

  // Loaded into a registry: listed by `rebay fields` with its origin.
  const std::vector<std::string> names = load_size_field_plugin(registry, library);
  ASSERT_EQ(names, std::vector<std::string>{"ring_refinement"});
  EXPECT_NE(registry.describe().find("ring_refinement - "), std::string::npos);
  EXPECT_NE(registry.describe().find(library.string()), std::string::npos);
  // Its own parameters are checked like built-in ones.
  ParamTable bad_params;
  bad_params.set("radius", 0.5).set("h_near", 0.01).set("h_farr", 0.1, {"case.toml", 40, 3});
  ParamTable u("size");
  u.set("type", "plugin").set("file", "libcustom_estimator.so").set("params", bad_params);
  try {
    registry.create(u, context);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml:40:3: size.params.h_farr: unknown key; did you "
                                         "mean 'h_far'?"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(work);
  fs::remove(log_path());
}

TEST(Plugin, RefusalsNameTheKeyAndTheFile) {
  const std::string missing = plugin_error("/nonexistent/libnothing.so");
  EXPECT_NE(missing.find("case.toml:31:8: size.file: the plug-in '/nonexistent/libnothing.so' does "
                         "not exist"),
            std::string::npos)
      << missing;

  const fs::path text = testing::scratch_path("not_a_library", ".so");
  {
    std::ofstream(text) << "this is not an ELF file\n";
  }
  const std::string not_library = plugin_error(text.string());
  EXPECT_NE(not_library.find("case.toml:31:8: size.file: the plug-in '" + text.string() +
                             "' is not a loadable shared library"),
            std::string::npos)
      << not_library;
  fs::remove(text);

  const std::string no_entry = plugin_error(REBAY_TEST_PLUGIN_NO_ENTRY);
  EXPECT_NE(no_entry.find("case.toml:31:8: size.file: the plug-in '" REBAY_TEST_PLUGIN_NO_ENTRY
                          "' has no entry point 'rebay_plugin_register'"),
            std::string::npos)
      << no_entry;

  const std::string wrong_abi = plugin_error(REBAY_TEST_PLUGIN_WRONG_ABI);
  EXPECT_NE(wrong_abi.find("case.toml:31:8: size.file: the plug-in '" REBAY_TEST_PLUGIN_WRONG_ABI
                           "' was built for plug-in ABI 999, but this rebay has ABI 1"),
            std::string::npos)
      << wrong_abi;

  const std::string throws = plugin_error(REBAY_TEST_PLUGIN_THROWS);
  EXPECT_NE(throws.find("failed to register its providers: the size-field provider 'twice'"),
            std::string::npos)
      << throws;
}

}  // namespace
}  // namespace rebay
