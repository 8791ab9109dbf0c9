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
// over the samples y_j. The second term is exactly g-Lipschitz; keeping h(x) in the minimum makes
// h_g equal to h wherever h is already graded (no bumps between samples). The inequality is
// therefore exact between the samples and holds elsewhere up to the variation of h inside one
// sample cell at a local minimum of h; a steeper h there is sampled more finely.
// A sample whose cone lies above another's at its own place lies above it everywhere (triangle
// inequality), so only the undominated samples are kept (found by a Dijkstra sweep over the
// quadtree's cells), in a bounding-volume tree that a branch-and-bound query descends, pruning
// every node whose smallest h plus g times its distance cannot beat the best cone found so far.
#pragma once

#include <cstdint>
#include <vector>

#include "size/size_context.hpp"
#include "size/size_field.hpp"

namespace rebay {

struct GradationOptions {
  double resolution = 1.0;            // sample cells <= resolution * local h
  double steep_resolution = 1.0 / 16; // ... near a local minimum where h is steeper than g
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
  std::size_t num_samples() const { return num_samples_; }    // samples of the base field taken
  std::size_t num_cones() const { return cone_pos_.size(); }   // of which undominated

 private:
  struct ConeNode {
    double x0, y0, x1, y1;  // bounding box of the node's samples
    double min_h;           // their smallest value
    Index first, count;     // a leaf: samples [first, first + count); else count = 0 and
    Index left, right;      //   children left, right
  };

  void build(const Box2& box);
  Index build_cone_tree(std::vector<Index>& ids, std::size_t lo, std::size_t hi);
  // The g-cone envelope of the kept samples, or `upper` if none is lower.
  double envelope(const Vec2& x, double upper) const;

  SizeFieldPtr base_;
  double g_;
  GradationOptions options_;
  std::size_t num_samples_ = 0;
  std::vector<ConeNode> nodes_;
  std::vector<Vec2> cone_pos_;  // the kept samples, in tree order
  std::vector<double> cone_h_;
};

}  // namespace rebay
