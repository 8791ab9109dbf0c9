// Gradation control for any size field (as Mmg's -hgrad, Borouchaki et al. 1997):
//
//   h_g(x) <= h_g(y) + g |x - y|   for all x, y,   and h_g <= h,
//
// with the largest such h_g: the inf-convolution h_g(x) = inf_y ( h(y) + g |x - y| ).
//
// Evaluation. The base field is sampled on an adaptive quadtree over a box (cells no larger than
// `resolution` times the local h, and `steep_resolution` times it where h falls faster than g next
// to a place h itself is the minimum). Then
//
//   h_g(x) = min( h(x), min_j ( h(y_j) + g |x - y_j| ) )
//
// over the samples y_j, found by a branch-and-bound search of the quadtree (each node knows the
// smallest sample below it). The second term is exactly g-Lipschitz; keeping h(x) in the minimum
// makes h_g equal to h wherever h is already graded (no bumps between samples). The inequality is
// therefore exact between the samples and holds elsewhere up to the variation of h inside one
// sample cell at a local minimum of h; a steeper h there is sampled more finely.
#pragma once

#include <cstdint>
#include <vector>

#include "size/size_context.hpp"
#include "size/size_field.hpp"

namespace rebay {

struct GradationOptions {
  double resolution = 1.0;            // sample cells <= resolution * local h
  double steep_resolution = 1.0 / 64; // ... near a local minimum where h is steeper than g
  int max_depth = 26;                 // quadtree levels below the root
  std::int64_t max_samples = 20'000'000;
};

class GradedSizeField final : public SizeField {
 public:
  // `box` is where the samples are taken (the domain's bounding box); h_g is defined everywhere.
  // Throws rebay::Error if g <= 0, the box is empty, or the field needs more than max_samples.
  GradedSizeField(SizeFieldPtr base, double g, const Box2& box, GradationOptions options = {});

  double size(const Vec2& x) const override;
  std::string name() const override { return base_->name(); }
  double lipschitz_bound() const override { return g_; }

  double gradation() const { return g_; }
  std::size_t num_samples() const { return sample_pos_.size(); }

 private:
  struct Node {
    double x0, y0, side;  // the square [x0, x0 + side] x [y0, y0 + side]
    double min_h;         // the smallest sample value in the subtree
    Index child;          // first of 4 consecutive children, or kNone for a leaf
    Index leaf;           // leaf id (index into leaf2sample / 5), or kNone
  };

  // The g-cone envelope of the samples below `upper` (returns `upper` if none is lower).
  double envelope(const Vec2& x, double upper) const;
  void build(const Box2& box);
  void update_minima();

  SizeFieldPtr base_;
  double g_;
  GradationOptions options_;
  std::vector<Node> nodes_;
  std::vector<Index> leaf2sample_;  // 5 per leaf: 4 corners, centre
  std::vector<Vec2> sample_pos_;
  std::vector<double> sample_h_;
};

}  // namespace rebay
