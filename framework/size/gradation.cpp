#include "size/gradation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "core/error.hpp"

namespace rebay {

namespace {

inline double box_distance(const Vec2& p, double x0, double y0, double side) {
  const double dx = std::max(std::max(x0 - p.x(), 0.0), p.x() - (x0 + side));
  const double dy = std::max(std::max(y0 - p.y(), 0.0), p.y() - (y0 + side));
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

GradedSizeField::GradedSizeField(SizeFieldPtr base, double g, const Box2& box,
                                 GradationOptions options)
    : base_(std::move(base)), g_(g), options_(options) {
  REBAY_CHECK(base_, "gradation of a null size field");
  REBAY_CHECK(g_ > 0.0 && std::isfinite(g_), "gradation must be a finite number > 0, got " << g_);
  REBAY_CHECK(!box.empty(), "gradation needs a non-empty box to sample the size field in");
  REBAY_CHECK(options_.max_depth >= 1 && options_.max_depth <= 30,
              "gradation: max_depth must be in [1, 30], got " << options_.max_depth);
  build(box);
}

void GradedSizeField::build(const Box2& box) {
  // The root square, slightly larger than the box so that its edges are sampled too.
  const Vec2 extent = box.size();
  double side = std::max(extent.x(), extent.y());
  side = std::max(side * (1.0 + 1e-9), 1e-300 + 1e-12 * box.lo.cwiseAbs().maxCoeff());
  const Vec2 origin = box.centre() - Vec2(0.5 * side, 0.5 * side);

  // Integer lattice of the finest level: a node at depth d spans 2^(D - d) lattice units, and a
  // leaf's centre is a lattice point too, hence D = max_depth + 1.
  const int depth_bits = options_.max_depth + 1;
  const double unit = side / static_cast<double>(std::uint64_t{1} << depth_bits);
  struct Build {
    std::uint32_t ix, iy, span;
    int depth;
  };
  std::vector<Build> info;
  std::unordered_map<std::uint64_t, Index> lattice2sample;

  auto sample_at = [&](std::uint32_t ix, std::uint32_t iy) -> Index {
    const std::uint64_t key = (std::uint64_t{ix} << 32) | iy;
    const auto it = lattice2sample.find(key);
    if (it != lattice2sample.end()) return it->second;
    const Vec2 p = origin + unit * Vec2(static_cast<double>(ix), static_cast<double>(iy));
    const double h = base_->size(p);
    REBAY_CHECK(h > 0.0 && std::isfinite(h),
                "gradation: the size field '" << base_->name() << "' is " << h << " at (" << p.x()
                                              << ", " << p.y()
                                              << "); a size must be positive and finite");
    REBAY_CHECK(static_cast<std::int64_t>(sample_pos_.size()) < options_.max_samples,
                "gradation: the size field '"
                    << base_->name() << "' needs more than " << options_.max_samples
                    << " samples over the box; it is too fine for the domain (h reaches " << h
                    << " at (" << p.x() << ", " << p.y() << "))");
    const Index id = static_cast<Index>(sample_pos_.size());
    sample_pos_.push_back(p);
    sample_h_.push_back(h);
    lattice2sample.emplace(key, id);
    return id;
  };

  // Makes node n a leaf with its 5 samples; returns (min, max) of their values.
  auto make_leaf = [&](Index n) {
    const Build b = info[n];
    const std::uint32_t s = b.span, hs = b.span / 2;
    const Index ids[5] = {sample_at(b.ix, b.iy), sample_at(b.ix + s, b.iy),
                          sample_at(b.ix, b.iy + s), sample_at(b.ix + s, b.iy + s),
                          sample_at(b.ix + hs, b.iy + hs)};
    nodes_[n].leaf = static_cast<Index>(leaf2sample_.size() / 5);
    leaf2sample_.insert(leaf2sample_.end(), ids, ids + 5);
  };
  auto leaf_range = [&](Index n) {
    const Index* ids = &leaf2sample_[5 * static_cast<std::size_t>(nodes_[n].leaf)];
    double lo = sample_h_[ids[0]], hi = lo;
    for (int k = 1; k < 5; ++k) lo = std::min(lo, sample_h_[ids[k]]), hi = std::max(hi, sample_h_[ids[k]]);
    return std::pair<double, double>(lo, hi);
  };
  auto split = [&](Index n, std::deque<Index>& queue) {
    const Build b = info[n];
    const std::uint32_t hs = b.span / 2;
    const Index first = static_cast<Index>(nodes_.size());
    nodes_[n].child = first;
    nodes_[n].leaf = kNone;
    const double child_side = nodes_[n].side * 0.5;
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t ix = b.ix + ((k & 1) ? hs : 0), iy = b.iy + ((k & 2) ? hs : 0);
      const Vec2 corner = origin + unit * Vec2(static_cast<double>(ix), static_cast<double>(iy));
      nodes_.push_back(Node{corner.x(), corner.y(), child_side, 0.0, kNone, kNone});
      info.push_back(Build{ix, iy, hs, b.depth + 1});
      make_leaf(first + k);
      queue.push_back(first + k);
    }
  };
  // Pass 1: cells no larger than `resolution` times the smallest h at their samples.
  auto refine = [&](std::deque<Index>& queue) {
    while (!queue.empty()) {
      const Index n = queue.front();
      queue.pop_front();
      if (info[n].depth >= options_.max_depth) continue;
      const auto [lo, hi] = leaf_range(n);
      if (nodes_[n].side > options_.resolution * lo) split(n, queue);
    }
  };

  nodes_.push_back(Node{origin.x(), origin.y(), side, 0.0, kNone, kNone});
  info.push_back(Build{0, 0, std::uint32_t{1} << depth_bits, 0});
  make_leaf(0);
  std::deque<Index> queue{0};
  refine(queue);

  // Pass 2: where h is steeper than g across a cell and one of the cell's samples is not below any
  // other sample's cone (h itself is the graded value there: a local minimum), sample more finely.
  for (int round = 0; round < 8; ++round) {
    update_minima();
    std::vector<Index> to_split;
    for (Index n = 0; n < static_cast<Index>(nodes_.size()); ++n) {
      if (nodes_[n].child != kNone || info[n].depth >= options_.max_depth) continue;
      const auto [lo, hi] = leaf_range(n);
      if (nodes_[n].side <= options_.steep_resolution * lo) continue;
      const Index* ids = &leaf2sample_[5 * static_cast<std::size_t>(nodes_[n].leaf)];
      bool steep = false;  // two samples of the cell differ by more than g times their distance
      for (int a = 0; a < 5 && !steep; ++a)
        for (int b = a + 1; b < 5 && !steep; ++b)
          steep = std::abs(sample_h_[ids[a]] - sample_h_[ids[b]]) >
                  g_ * (sample_pos_[ids[a]] - sample_pos_[ids[b]]).norm() * (1.0 + 1e-9);
      if (!steep) continue;
      bool active = false;
      for (int k = 0; k < 5 && !active; ++k)
        active = envelope(sample_pos_[ids[k]], sample_h_[ids[k]]) >= sample_h_[ids[k]];
      if (active) to_split.push_back(n);
    }
    if (to_split.empty()) break;
    for (const Index n : to_split) split(n, queue);
    refine(queue);
  }
  update_minima();
}

void GradedSizeField::update_minima() {
  for (Index n = static_cast<Index>(nodes_.size()) - 1; n >= 0; --n) {
    Node& node = nodes_[n];
    if (node.child == kNone) {
      const Index* ids = &leaf2sample_[5 * static_cast<std::size_t>(node.leaf)];
      double m = sample_h_[ids[0]];
      for (int k = 1; k < 5; ++k) m = std::min(m, sample_h_[ids[k]]);
      node.min_h = m;
    } else {
      double m = nodes_[node.child].min_h;
      for (int k = 1; k < 4; ++k) m = std::min(m, nodes_[node.child + k].min_h);
      node.min_h = m;
    }
  }
}

double GradedSizeField::envelope(const Vec2& x, double upper) const {
  double best = upper;
  Index stack[4 * 32];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.min_h + g_ * box_distance(x, node.x0, node.y0, node.side) >= best) continue;
    if (node.child == kNone) {
      const Index* ids = &leaf2sample_[5 * static_cast<std::size_t>(node.leaf)];
      for (int k = 0; k < 5; ++k)
        best = std::min(best, sample_h_[ids[k]] + g_ * (x - sample_pos_[ids[k]]).norm());
      continue;
    }
    // Children ordered by lower bound; the most promising is pushed last (searched first).
    Index order[4];
    double bound[4];
    int count = 0;
    for (int k = 0; k < 4; ++k) {
      const Index c = node.child + k;
      const Node& cn = nodes_[c];
      const double lb = cn.min_h + g_ * box_distance(x, cn.x0, cn.y0, cn.side);
      if (lb >= best) continue;
      int i = count++;
      while (i > 0 && bound[i - 1] < lb) order[i] = order[i - 1], bound[i] = bound[i - 1], --i;
      order[i] = c, bound[i] = lb;
    }
    for (int i = 0; i < count; ++i) stack[top++] = order[i];
  }
  return best;
}

double GradedSizeField::size(const Vec2& x) const { return envelope(x, base_->size(x)); }

}  // namespace rebay
