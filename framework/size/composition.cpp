#include "size/composition.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace rebay {

MinSizeField::MinSizeField(std::vector<SizeFieldPtr> parts) : parts_(std::move(parts)) {
  REBAY_CHECK(!parts_.empty(), "a minimum of size fields needs at least one field");
  for (const SizeFieldPtr& p : parts_) REBAY_CHECK(p, "a part of a minimum of size fields is null");
}

double MinSizeField::size(const Vec2& x) const {
  double h = parts_[0]->size(x);
  for (std::size_t i = 1; i < parts_.size(); ++i) h = std::min(h, parts_[i]->size(x));
  return h;
}

double MinSizeField::size3(const Vec3& x) const {
  double h = parts_[0]->size3(x);
  for (std::size_t i = 1; i < parts_.size(); ++i) h = std::min(h, parts_[i]->size3(x));
  return h;
}

void MinSizeField::size_batch(std::span<const Vec2> xs, std::span<double> out) const {
  parts_[0]->size_batch(xs, out);
  std::vector<double> scratch(xs.size());
  for (std::size_t i = 1; i < parts_.size(); ++i) {
    parts_[i]->size_batch(xs, scratch);
    for (std::size_t k = 0; k < xs.size(); ++k) out[k] = std::min(out[k], scratch[k]);
  }
}

double MinSizeField::lipschitz_bound() const {
  // A minimum of L_i-Lipschitz functions is max_i L_i-Lipschitz.
  double bound = 0.0;
  for (const SizeFieldPtr& p : parts_) bound = std::max(bound, p->lipschitz_bound());
  return bound;
}

ClampedSizeField::ClampedSizeField(SizeFieldPtr base, double hmin, double hmax)
    : base_(std::move(base)), hmin_(hmin), hmax_(hmax) {
  REBAY_CHECK(base_, "clamping a null size field");
  REBAY_CHECK(hmin_ >= 0.0 && hmin_ <= hmax_,
              "clamping needs 0 <= hmin <= hmax, got hmin = " << hmin_ << ", hmax = " << hmax_);
}

double ClampedSizeField::size(const Vec2& x) const {
  return std::min(hmax_, std::max(hmin_, base_->size(x)));
}

void ClampedSizeField::size_batch(std::span<const Vec2> xs, std::span<double> out) const {
  base_->size_batch(xs, out);
  for (double& h : out) h = std::min(hmax_, std::max(hmin_, h));
}

ScaledSizeField::ScaledSizeField(SizeFieldPtr base, double factor)
    : base_(std::move(base)), factor_(factor) {
  REBAY_CHECK(base_, "scaling a null size field");
  REBAY_CHECK(factor_ > 0.0 && std::isfinite(factor_),
              "a size scale factor must be finite and > 0, got " << factor_);
}

void ScaledSizeField::size_batch(std::span<const Vec2> xs, std::span<double> out) const {
  base_->size_batch(xs, out);
  for (double& h : out) h *= factor_;
}

}  // namespace rebay
