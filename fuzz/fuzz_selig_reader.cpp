// libFuzzer target: the Selig airfoil .dat reader (framework/io/selig_reader.hpp) and the closed
// curve built from what it accepted.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_error.hpp"
#include "io/selig_reader.hpp"
#include "mesh/domain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rebay::fuzz::run_expecting_clean_errors("fuzz_selig_reader", [&] {
    const rebay::SeligAirfoil foil = rebay::parse_selig(text, "fuzz.dat");
    for (const rebay::Vec2& p : foil.points)
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) rebay::fuzz::fail("fuzz_selig_reader", "accepted a non-finite point");
    const rebay::BoundaryLoop loop = rebay::make_closed_curve("fuzz", foil.points);
    for (const rebay::CurvePiece& piece : loop.pieces) (void)piece.eval(0.25);
  });
  return 0;
}
