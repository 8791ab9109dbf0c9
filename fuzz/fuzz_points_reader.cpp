// libFuzzer target: the points file of `rebay triangulate` (framework/io/points_reader.hpp), then
// the Delaunay triangulation of whatever it accepted (validate() must pass).
#include <cmath>
#include <cstdint>
#include <string_view>

#include "delaunay/delaunay.hpp"
#include "fuzz_error.hpp"
#include "io/points_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rebay::fuzz::run_expecting_clean_errors("fuzz_points_reader", [&] {
    const std::vector<rebay::Vec2> points = rebay::parse_points(text, "fuzz.txt");
    for (const rebay::Vec2& p : points)
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) rebay::fuzz::fail("fuzz_points_reader", "accepted a non-finite point");
    if (points.size() > 20000) return;
    const rebay::DelaunayResult r = rebay::delaunay_triangulate(points);
    const std::string v = rebay::validate(r.tri, {.check_delaunay = true});
    if (!v.empty()) rebay::fuzz::fail("fuzz_points_reader", "invalid triangulation: " + v);
  });
  return 0;
}
