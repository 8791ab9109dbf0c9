// SizeField: the one interface through which every size function reaches the mesher.
//
// A size field gives the target *edge length* h at a point. It is const and thread-safe: the mesher,
// the estimators and the benchmarks may call it from several threads at once. The paper's f(x) is a
// circumradius; the conversion lives in circumradius_from_edge_length() below and nowhere else.
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "core/types.hpp"

namespace rebay {

// For an equilateral triangle of edge h the circumradius is h / sqrt(3) (paper section 5: f is the
// prescribed circumradius).
inline double circumradius_from_edge_length(double h) { return h * 0.57735026918962576451; }
inline double edge_length_from_circumradius(double rho) { return rho * 1.7320508075688772935; }

class SizeField {
 public:
  virtual ~SizeField() = default;
  // Target edge length h at x; positive and finite wherever the field is valid.
  virtual double size(const Vec2& x) const = 0;
  // Batch evaluation; the default loops over size(). out.size() must equal xs.size().
  virtual void size_batch(std::span<const Vec2> xs, std::span<double> out) const {
    for (std::size_t i = 0; i < xs.size(); ++i) out[i] = size(xs[i]);
  }
  // The provider's registered name ("uniform", "background_mesh", ...).
  virtual std::string name() const = 0;
  // Target edge length at a point of space, for the tetrahedral mesher (tet/). The default is the
  // planar field at (x, y), i.e. constant along z; providers that know z override it (uniform,
  // formula).
  virtual double size3(const Vec3& x) const { return size(Vec2(x.x(), x.y())); }
  // An upper bound of |h(x) - h(y)| / |x - y| over the plane, or infinity when unknown. Gradation
  // (size/gradation.hpp) is skipped for a field whose bound is already within the requested g.
  virtual double lipschitz_bound() const { return std::numeric_limits<double>::infinity(); }
};

using SizeFieldPtr = std::shared_ptr<const SizeField>;

// The constant field; the simplest provider, defined here because the mesher's tests need it.
class UniformSizeField final : public SizeField {
 public:
  explicit UniformSizeField(double h) : h_(h) {}
  double size(const Vec2&) const override { return h_; }
  double size3(const Vec3&) const override { return h_; }
  std::string name() const override { return "uniform"; }
  double lipschitz_bound() const override { return 0.0; }
  double h() const { return h_; }

 private:
  double h_;
};

}  // namespace rebay
