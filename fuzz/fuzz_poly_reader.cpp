// libFuzzer target: Triangle's .poly reader (framework/io/poly_reader.hpp) and the loops it builds.
#include <cstdint>
#include <string>

#include "fuzz_error.hpp"
#include "io/poly_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rebay::fuzz::run_expecting_clean_errors("fuzz_poly_reader", [&] {
    const rebay::PolyFile poly = rebay::parse_poly(text, "fuzz.poly");
    const rebay::Domain domain = rebay::poly_to_domain(poly, "fuzz.poly");
    for (const rebay::BoundaryLoop& loop : domain.loops)
      for (const rebay::CurvePiece& piece : loop.pieces) (void)piece.eval(0.5);
  });
  return 0;
}
