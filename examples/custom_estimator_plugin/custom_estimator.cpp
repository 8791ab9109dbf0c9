// An example size-field plug-in: refinement along a ring, the shape a user's own error estimator
// might produce around a feature it knows of (a vortex core, a shock standing off a body).
//
//   h(x) = h_far + (h_near - h_far) * exp( -((|x - centre| - radius) / width)^2 )
//
// It includes exactly one rebay header and exports one entry point with REBAY_PLUGIN.
#include <cmath>
#include <memory>

#include <rebay/plugin_api.hpp>

namespace {

class RingRefinement final : public rebay::SizeField {
 public:
  RingRefinement(rebay::Vec2 centre, double radius, double width, double h_near, double h_far)
      : centre_(centre), radius_(radius), width_(width), h_near_(h_near), h_far_(h_far) {}

  // Const and free of shared mutable state, hence thread-safe as rebay requires.
  double size(const rebay::Vec2& x) const override {
    const double s = ((x - centre_).norm() - radius_) / width_;
    return h_far_ + (h_near_ - h_far_) * std::exp(-s * s);
  }
  std::string name() const override { return "ring_refinement"; }

 private:
  rebay::Vec2 centre_;
  double radius_, width_, h_near_, h_far_;
};

rebay::SizeFieldPtr make_ring(const rebay::ParamTable& p, const rebay::SizeFieldContext&,
                              const rebay::SizeFieldRegistry&) {
  const std::vector<double>& c = p.get_doubles("centre");
  if (c.size() != 2) p.fail("centre", "must be a list of two numbers [x, y]");
  const double h_near = p.get_positive("h_near"), h_far = p.get_positive("h_far");
  if (h_near > h_far) p.fail("h_near", "must not exceed h_far");
  return std::make_shared<RingRefinement>(rebay::Vec2(c[0], c[1]), p.get_double("radius"),
                                          p.get_positive("width"), h_near, h_far);
}

void register_providers(rebay::SizeFieldRegistry& registry) {
  using rebay::ParamSpec;
  using rebay::ParamType;
  registry.add({"ring_refinement",
                "h_far away from a ring, down to h_near on it (a Gaussian profile of the given width)",
                {ParamSpec::with_default("centre", std::vector<double>{0.0, 0.0}, "the ring's centre [x, y]"),
                 ParamSpec::required_param("radius", ParamType::Double, "the ring's radius"),
                 ParamSpec::with_default("width", 0.1, "the profile's width (> 0)"),
                 ParamSpec::required_param("h_near", ParamType::Double, "the size on the ring"),
                 ParamSpec::required_param("h_far", ParamType::Double, "the size far from it")},
                make_ring});
}

}  // namespace

REBAY_PLUGIN(register_providers)
