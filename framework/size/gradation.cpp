#include "size/gradation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <queue>
#include <unordered_map>

#include "core/error.hpp"

namespace rebay {

namespace {

inline double box_distance(const Vec2& p, double x0, double y0, double x1, double y1) {
  const double dx = std::max(std::max(x0 - p.x(), 0.0), p.x() - x1);
  const double dy = std::max(std::max(y0 - p.y(), 0.0), p.y() - y1);
  return std::sqrt(dx * dx + dy * dy);
}

// The sampling quadtree (build time only). A node at depth d spans 2^(D - d) units of an integer
// lattice, D = max_depth + 1, so that a leaf's corners and centre are lattice points, shared
// between neighbouring leaves through a hash map.
struct SampleTree {
  struct Cell {
    std::uint32_t ix, iy, span;
    int depth;
    Index child = kNone;  // first of 4, or kNone for a leaf
    Index leaf = kNone;   // index into leaf2sample / 5 while a leaf
  };
  std::vector<Cell> cells;
  std::vector<Index> leaf2sample;  // 5 per leaf (stale entries stay for split leaves)
  std::vector<Vec2> pos;
  std::vector<double> h;
  std::unordered_map<std::uint64_t, Index> lattice2sample;
};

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
  const Vec2 extent = box.size();
  double side = std::max(extent.x(), extent.y());
  side = std::max(side * (1.0 + 1e-9), 1e-300 + 1e-12 * box.lo.cwiseAbs().maxCoeff());
  const Vec2 origin = box.centre() - Vec2(0.5 * side, 0.5 * side);
  const int depth_bits = options_.max_depth + 1;
  const double unit = side / static_cast<double>(std::uint64_t{1} << depth_bits);

  SampleTree tree;
  auto sample_at = [&](std::uint32_t ix, std::uint32_t iy) -> Index {
    const std::uint64_t key = (std::uint64_t{ix} << 32) | iy;
    const auto it = tree.lattice2sample.find(key);
    if (it != tree.lattice2sample.end()) return it->second;
    const Vec2 p = origin + unit * Vec2(static_cast<double>(ix), static_cast<double>(iy));
    const double h = base_->size(p);
    REBAY_CHECK(h > 0.0 && std::isfinite(h),
                "gradation: the size field '" << base_->name() << "' is " << h << " at (" << p.x()
                                              << ", " << p.y()
                                              << "); a size must be positive and finite");
    REBAY_CHECK(static_cast<std::int64_t>(tree.pos.size()) < options_.max_samples,
                "gradation: the size field '"
                    << base_->name() << "' needs more than " << options_.max_samples
                    << " samples over the box; it is too fine for the domain (h reaches " << h
                    << " at (" << p.x() << ", " << p.y() << "))");
    const Index id = static_cast<Index>(tree.pos.size());
    tree.pos.push_back(p);
    tree.h.push_back(h);
    tree.lattice2sample.emplace(key, id);
    return id;
  };
  auto make_leaf = [&](Index c) {
    const SampleTree::Cell b = tree.cells[c];
    const std::uint32_t s = b.span, hs = b.span / 2;
    const Index ids[5] = {sample_at(b.ix, b.iy), sample_at(b.ix + s, b.iy),
                          sample_at(b.ix, b.iy + s), sample_at(b.ix + s, b.iy + s),
                          sample_at(b.ix + hs, b.iy + hs)};
    tree.cells[c].leaf = static_cast<Index>(tree.leaf2sample.size() / 5);
    tree.leaf2sample.insert(tree.leaf2sample.end(), ids, ids + 5);
  };
  auto leaf_ids = [&](Index c) {
    return &tree.leaf2sample[5 * static_cast<std::size_t>(tree.cells[c].leaf)];
  };
  auto leaf_min = [&](Index c) {
    const Index* ids = leaf_ids(c);
    double lo = tree.h[ids[0]];
    for (int k = 1; k < 5; ++k) lo = std::min(lo, tree.h[ids[k]]);
    return lo;
  };
  auto cell_side = [&](Index c) { return unit * static_cast<double>(tree.cells[c].span); };
  auto split = [&](Index c, std::deque<Index>& queue) {
    const SampleTree::Cell b = tree.cells[c];
    const std::uint32_t hs = b.span / 2;
    const Index first = static_cast<Index>(tree.cells.size());
    tree.cells[c].child = first;
    tree.cells[c].leaf = kNone;
    for (int k = 0; k < 4; ++k) {
      tree.cells.push_back(SampleTree::Cell{b.ix + ((k & 1) ? hs : 0), b.iy + ((k & 2) ? hs : 0),
                                            hs, b.depth + 1});
      make_leaf(first + k);
      queue.push_back(first + k);
    }
  };
  // Pass 1: cells no larger than `resolution` times the smallest h at their samples.
  auto refine = [&](std::deque<Index>& queue) {
    while (!queue.empty()) {
      const Index c = queue.front();
      queue.pop_front();
      if (tree.cells[c].depth < options_.max_depth && cell_side(c) > options_.resolution * leaf_min(c))
        split(c, queue);
    }
  };
  // The graded sample values H (Dijkstra over the samples, each leaf's five samples joined): the
  // graph distances are at least the Euclidean ones, so H_j < h_j proves j's cone dominated.
  std::vector<double> H;
  auto sweep = [&] {
    const std::size_t n = tree.pos.size();
    std::vector<Index> offset(n + 1, 0), sample2leaf;
    std::vector<Index> live;
    for (Index c = 0; c < static_cast<Index>(tree.cells.size()); ++c)
      if (tree.cells[c].child == kNone) live.push_back(c);
    for (const Index c : live)
      for (int k = 0; k < 5; ++k) ++offset[static_cast<std::size_t>(leaf_ids(c)[k]) + 1];
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
    sample2leaf.resize(static_cast<std::size_t>(offset[n]));
    std::vector<Index> fill(offset.begin(), offset.end() - 1);
    for (const Index c : live)
      for (int k = 0; k < 5; ++k)
        sample2leaf[static_cast<std::size_t>(fill[static_cast<std::size_t>(leaf_ids(c)[k])]++)] = c;
    H = tree.h;
    using Item = std::pair<double, Index>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (std::size_t i = 0; i < n; ++i) heap.emplace(H[i], static_cast<Index>(i));
    while (!heap.empty()) {
      const auto [value, j] = heap.top();
      heap.pop();
      if (value > H[static_cast<std::size_t>(j)]) continue;
      for (Index e = offset[static_cast<std::size_t>(j)]; e < offset[static_cast<std::size_t>(j) + 1]; ++e) {
        const Index* ids = leaf_ids(sample2leaf[static_cast<std::size_t>(e)]);
        for (int k = 0; k < 5; ++k) {
          const std::size_t m = static_cast<std::size_t>(ids[k]);
          const double candidate = value + g_ * (tree.pos[m] - tree.pos[static_cast<std::size_t>(j)]).norm();
          if (candidate < H[m]) {
            H[m] = candidate;
            heap.emplace(candidate, ids[k]);
          }
        }
      }
    }
  };

  tree.cells.push_back(SampleTree::Cell{0, 0, std::uint32_t{1} << depth_bits, 0});
  make_leaf(0);
  std::deque<Index> queue{0};
  refine(queue);

  // Pass 2: where h is steeper than g across a cell and one of the cell's samples is undominated
  // (h itself is the graded value there: a local minimum), sample more finely.
  for (int round = 0; round < 8; ++round) {
    sweep();
    std::vector<Index> to_split;
    for (Index c = 0; c < static_cast<Index>(tree.cells.size()); ++c) {
      if (tree.cells[c].child != kNone || tree.cells[c].depth >= options_.max_depth) continue;
      if (cell_side(c) <= options_.steep_resolution * leaf_min(c)) continue;
      const Index* ids = leaf_ids(c);
      bool steep = false;  // two samples of the cell differ by more than g times their distance
      for (int a = 0; a < 5 && !steep; ++a)
        for (int b = a + 1; b < 5 && !steep; ++b)
          steep = std::abs(tree.h[ids[a]] - tree.h[ids[b]]) >
                  g_ * (tree.pos[ids[a]] - tree.pos[ids[b]]).norm() * (1.0 + 1e-9);
      if (!steep) continue;
      bool active = false;
      for (int k = 0; k < 5 && !active; ++k) active = H[ids[k]] >= tree.h[ids[k]];
      if (active) to_split.push_back(c);
    }
    if (to_split.empty()) break;
    for (const Index c : to_split) split(c, queue);
    refine(queue);
  }
  sweep();

  // Keep the undominated samples, in a bounding-volume tree.
  num_samples_ = tree.pos.size();
  std::vector<Index> kept;
  for (std::size_t i = 0; i < tree.pos.size(); ++i)
    if (H[i] >= tree.h[i]) kept.push_back(static_cast<Index>(i));
  cone_pos_.reserve(kept.size());
  cone_h_.reserve(kept.size());
  nodes_.reserve(2 * kept.size() / 4 + 1);
  std::vector<Index> order = kept;
  for (Index& i : order) {  // positions and values, addressed through `order` while building
    cone_pos_.push_back(tree.pos[static_cast<std::size_t>(i)]);
    cone_h_.push_back(tree.h[static_cast<std::size_t>(i)]);
    i = static_cast<Index>(cone_pos_.size() - 1);
  }
  build_cone_tree(order, 0, order.size());
  // Put the samples in tree order so that a leaf's samples are contiguous.
  std::vector<Vec2> pos(order.size());
  std::vector<double> hs(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    pos[k] = cone_pos_[static_cast<std::size_t>(order[k])];
    hs[k] = cone_h_[static_cast<std::size_t>(order[k])];
  }
  cone_pos_ = std::move(pos);
  cone_h_ = std::move(hs);
}

Index GradedSizeField::build_cone_tree(std::vector<Index>& ids, std::size_t lo, std::size_t hi) {
  constexpr std::size_t kLeafSize = 8;
  ConeNode node{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity(), static_cast<Index>(lo), 0, kNone, kNone};
  for (std::size_t k = lo; k < hi; ++k) {
    const Vec2& p = cone_pos_[static_cast<std::size_t>(ids[k])];
    node.x0 = std::min(node.x0, p.x()), node.y0 = std::min(node.y0, p.y());
    node.x1 = std::max(node.x1, p.x()), node.y1 = std::max(node.y1, p.y());
    node.min_h = std::min(node.min_h, cone_h_[static_cast<std::size_t>(ids[k])]);
  }
  const Index id = static_cast<Index>(nodes_.size());
  nodes_.push_back(node);
  if (hi - lo <= kLeafSize) {
    nodes_[static_cast<std::size_t>(id)].count = static_cast<Index>(hi - lo);
    return id;
  }
  // Median split along the longer side of the box.
  const int axis = node.x1 - node.x0 >= node.y1 - node.y0 ? 0 : 1;
  const std::size_t mid = lo + (hi - lo) / 2;
  std::nth_element(ids.begin() + static_cast<std::ptrdiff_t>(lo),
                   ids.begin() + static_cast<std::ptrdiff_t>(mid),
                   ids.begin() + static_cast<std::ptrdiff_t>(hi), [&](Index a, Index b) {
                     return cone_pos_[static_cast<std::size_t>(a)][axis] <
                            cone_pos_[static_cast<std::size_t>(b)][axis];
                   });
  const Index left = build_cone_tree(ids, lo, mid);
  const Index right = build_cone_tree(ids, mid, hi);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

double GradedSizeField::envelope(const Vec2& x, double upper) const {
  if (nodes_.empty()) return upper;
  double best = upper;
  Index stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const ConeNode& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (node.min_h + g_ * box_distance(x, node.x0, node.y0, node.x1, node.y1) >= best) continue;
    if (node.count > 0) {
      for (Index k = node.first; k < node.first + node.count; ++k)
        best = std::min(best, cone_h_[static_cast<std::size_t>(k)] +
                                  g_ * (x - cone_pos_[static_cast<std::size_t>(k)]).norm());
      continue;
    }
    // The child with the smaller lower bound is searched first (pushed last).
    const ConeNode& l = nodes_[static_cast<std::size_t>(node.left)];
    const ConeNode& r = nodes_[static_cast<std::size_t>(node.right)];
    const double bl = l.min_h + g_ * box_distance(x, l.x0, l.y0, l.x1, l.y1);
    const double br = r.min_h + g_ * box_distance(x, r.x0, r.y0, r.x1, r.y1);
    const bool left_first = bl <= br;
    const Index first = left_first ? node.left : node.right, second = left_first ? node.right : node.left;
    const double b_first = left_first ? bl : br, b_second = left_first ? br : bl;
    if (b_second < best) stack[top++] = second;
    if (b_first < best) stack[top++] = first;
  }
  return best;
}

double GradedSizeField::size(const Vec2& x) const { return envelope(x, base_->size(x)); }

}  // namespace rebay
