// Composition of size fields: pointwise minimum, clamping to [hmin, hmax], scaling.
// (Gradation, the fourth operation, is in size/gradation.hpp.)
#pragma once

#include <algorithm>
#include <vector>

#include "size/size_field.hpp"

namespace rebay {

// h(x) = min_i h_i(x). The mesh must satisfy every part, so the smallest size wins.
class MinSizeField final : public SizeField {
 public:
  explicit MinSizeField(std::vector<SizeFieldPtr> parts);
  double size(const Vec2& x) const override;
  double size3(const Vec3& x) const override;
  void size_batch(std::span<const Vec2> xs, std::span<double> out) const override;
  std::string name() const override { return "min"; }
  double lipschitz_bound() const override;
  const std::vector<SizeFieldPtr>& parts() const { return parts_; }

 private:
  std::vector<SizeFieldPtr> parts_;
};

// h(x) = min(hmax, max(hmin, h_base(x))). hmin = 0 and hmax = infinity leave that side open.
class ClampedSizeField final : public SizeField {
 public:
  ClampedSizeField(SizeFieldPtr base, double hmin, double hmax);
  double size(const Vec2& x) const override;
  double size3(const Vec3& x) const override { return std::min(hmax_, std::max(hmin_, base_->size3(x))); }
  void size_batch(std::span<const Vec2> xs, std::span<double> out) const override;
  std::string name() const override { return base_->name(); }
  double lipschitz_bound() const override { return base_->lipschitz_bound(); }

 private:
  SizeFieldPtr base_;
  double hmin_, hmax_;
};

// h(x) = factor h_base(x), factor > 0 (a global refinement knob).
class ScaledSizeField final : public SizeField {
 public:
  ScaledSizeField(SizeFieldPtr base, double factor);
  double size(const Vec2& x) const override { return factor_ * base_->size(x); }
  double size3(const Vec3& x) const override { return factor_ * base_->size3(x); }
  void size_batch(std::span<const Vec2> xs, std::span<double> out) const override;
  std::string name() const override { return base_->name(); }
  double lipschitz_bound() const override { return factor_ * base_->lipschitz_bound(); }

 private:
  SizeFieldPtr base_;
  double factor_;
};

}  // namespace rebay
