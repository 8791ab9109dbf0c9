#include "mesh/boundary_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <unordered_map>

#include "core/error.hpp"
#include "geometry/predicates.hpp"
#include "geometry/scale_limits.hpp"

namespace rebay {

namespace {

// Samples of a piece: parameters, points and the cumulative integral of ds / h.
struct Samples {
  std::vector<double> s;
  std::vector<Vec2> x;
  std::vector<double> g;
};

Samples sample_piece(const CurvePiece& piece, const SizeField& size, const std::string& loop_name) {
  Samples out;
  auto fill = [&](int m) {
    out.s.resize(m + 1), out.x.resize(m + 1), out.g.assign(m + 1, 0.0);
    for (int j = 0; j <= m; ++j) {
      out.s[j] = static_cast<double>(j) / m;
      out.x[j] = piece.eval(out.s[j]);
      REBAY_CHECK(std::isfinite(out.x[j].x()) && std::isfinite(out.x[j].y()),
                  "curve '" << loop_name << "': non-finite point at parameter " << out.s[j]);
    }
    double length = 0, hmin = INFINITY;
    for (int j = 1; j <= m; ++j) {
      const Vec2 mid = 0.5 * (out.x[j - 1] + out.x[j]);
      const double h = size.size(mid);
      REBAY_CHECK(h > 0 && std::isfinite(h), "size field '" << size.name() << "' gives h = " << h
                                                   << " at (" << mid.x() << ", " << mid.y()
                                                   << ") on curve '" << loop_name
                                                   << "'; h must be positive and finite");
      const double ds = (out.x[j] - out.x[j - 1]).norm();
      length += ds;
      hmin = std::min(hmin, h);
      out.g[j] = out.g[j - 1] + ds / h;
    }
    return std::pair(length, hmin);
  };
  int m = piece.straight ? 16 : 256;
  auto [length, hmin] = fill(m);
  // Resolve the size field and the curve at least 8 samples per target segment.
  const double wanted = std::ceil(8.0 * length / hmin);
  if (wanted > m) {
    REBAY_CHECK(wanted < 5e7, "curve '" << loop_name << "' would need about " << wanted / 8
                                          << " boundary points; is the size field too small?");
    fill(static_cast<int>(wanted));
  }
  return out;
}

double orient_area(const std::vector<Vec2>& pts, const std::vector<Index>& ids) {
  double a = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vec2& p = pts[ids[i]];
    const Vec2& q = pts[ids[(i + 1) % ids.size()]];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

// The bounding box of every curve, sampled, against the meshers' coordinate range.
void check_curves_scale(const Domain& domain) {
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const BoundaryLoop& loop : domain.loops)
    for (const CurvePiece& piece : loop.pieces)
      for (int j = 0; j <= 16; ++j) {
        const Vec2 p = piece.eval(j / 16.0);
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;  // reported with the curve's name later
        lo_x = std::min(lo_x, p.x()), hi_x = std::max(hi_x, p.x());
        lo_y = std::min(lo_y, p.y()), hi_y = std::max(hi_y, p.y());
      }
  if (!(lo_x <= hi_x)) return;
  const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
  const double magnitude = std::max({std::abs(lo_x), std::abs(hi_x), std::abs(lo_y), std::abs(hi_y)});
  check_domain_scale(extent, magnitude);
}

}  // namespace

BoundaryMesh discretise_boundary(const Domain& domain, const SizeField& size) {
  REBAY_CHECK(!domain.loops.empty(), "the domain has no boundary curve");
  check_curves_scale(domain);
  BoundaryMesh out;
  std::unordered_map<std::string, Index> marker_ids;
  for (std::size_t l = 0; l < domain.loops.size(); ++l) {
    const BoundaryLoop& loop = domain.loops[l];
    REBAY_CHECK(!loop.pieces.empty(), "curve '" << loop.name << "' has no pieces");
    out.loop_names.push_back(loop.name);
    const Index first_edge = static_cast<Index>(out.edges.size());
    const Index first_vertex = static_cast<Index>(out.points.size());
    for (const CurvePiece& piece : loop.pieces) {
      const Index piece_id = static_cast<Index>(out.pieces.size());
      out.pieces.push_back(piece);
      out.piece2loop.push_back(static_cast<Index>(l));
      auto [it, inserted] = marker_ids.emplace(piece.marker, static_cast<Index>(out.marker_names.size()));
      if (inserted) out.marker_names.push_back(piece.marker);
      out.piece2marker.push_back(it->second);

      const Samples smp = sample_piece(piece, size, loop.name);
      const double total = smp.g.back();
      int n = std::max(1, static_cast<int>(std::lround(total)));
      if (loop.pieces.size() == 1) n = std::max(n, 3);  // a closed curve needs three edges at least
      else if (loop.pieces.size() == 2) n = std::max(n, 2);
      // Vertex at the piece start, then n - 1 interior vertices at equal steps of the integral.
      std::vector<double> params{0.0};
      std::size_t j = 0;
      for (int i = 1; i < n; ++i) {
        const double target = total * i / n;
        while (j + 1 < smp.g.size() && smp.g[j + 1] < target) ++j;
        const double w = (smp.g[j + 1] > smp.g[j]) ? (target - smp.g[j]) / (smp.g[j + 1] - smp.g[j]) : 0.0;
        params.push_back(smp.s[j] + w * (smp.s[j + 1] - smp.s[j]));
      }
      params.push_back(1.0);
      const Index start = static_cast<Index>(out.points.size());
      for (std::size_t i = 0; i + 1 < params.size(); ++i) {
        out.points.push_back(i == 0 ? smp.x.front() : piece.eval(params[i]));
        out.vert2loop.push_back(static_cast<Index>(l));
        // The edge to the next vertex; the last one's end is patched to the next piece's start.
        out.edges.push_back({start + static_cast<Index>(i), start + static_cast<Index>(i) + 1, piece_id,
                             params[i], params[i + 1]});
      }
    }
    // Close the loop: the last edge ends at the loop's first vertex.
    out.edges.back().b = first_vertex;
    const Index nv = static_cast<Index>(out.points.size()) - first_vertex;
    REBAY_CHECK(nv >= 3, "curve '" << loop.name << "' has fewer than 3 points after discretisation");
    // Consecutive pieces must meet: each piece's end is the next one's start.
    for (std::size_t k = 0; k < loop.pieces.size(); ++k) {
      const Vec2 end = loop.pieces[k].eval(1.0);
      const Vec2 next = loop.pieces[(k + 1) % loop.pieces.size()].eval(0.0);
      REBAY_CHECK((end - next).norm() <= 1e-12 * (1.0 + end.norm()),
                  "curve '" << loop.name << "': piece " << k << " ends at (" << end.x() << ", "
                            << end.y() << ") but the next piece starts at (" << next.x() << ", "
                            << next.y() << ")");
    }
    // Orientation: the outer loop CCW, holes CW (the domain on the left of every edge).
    std::vector<Index> ids(static_cast<std::size_t>(nv));
    for (Index i = 0; i < nv; ++i) ids[i] = first_vertex + i;
    const double area = orient_area(out.points, ids);
    REBAY_CHECK(area != 0.0, "curve '" << loop.name << "' encloses no area");
    const bool want_ccw = (l == 0);
    if ((area > 0) != want_ccw) {
      std::reverse(out.edges.begin() + first_edge, out.edges.end());
      for (auto e = out.edges.begin() + first_edge; e != out.edges.end(); ++e) {
        std::swap(e->a, e->b);
        std::swap(e->s_a, e->s_b);
      }
    }
  }
  validate_boundary(out);
  return out;
}

namespace {

bool strictly_between(const Vec2& a, const Vec2& b, const Vec2& p) {  // p collinear with a, b
  auto less = [](const Vec2& u, const Vec2& v) { return u.x() < v.x() || (u.x() == v.x() && u.y() < v.y()); };
  return (less(a, p) && less(p, b)) || (less(b, p) && less(p, a));
}

// Do closed segments ab and cd share a point? (exact)
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  auto on = [](const Vec2& u, const Vec2& v, const Vec2& p, int o) {
    return o == 0 && (p == u || p == v || strictly_between(u, v, p));
  };
  return on(a, b, c, o1) || on(a, b, d, o2) || on(c, d, a, o3) || on(c, d, b, o4);
}

// Crossing-number point-in-polygon test against the edges of one loop (exact); p off the loop.
bool inside_loop(const BoundaryMesh& bm, Index loop, const Vec2& p) {
  bool inside = false;
  for (const BoundaryEdge& e : bm.edges) {
    if (bm.piece2loop[e.piece] != loop) continue;
    const Vec2& a = bm.points[e.a];
    const Vec2& b = bm.points[e.b];
    const bool a_above = a.y() > p.y(), b_above = b.y() > p.y();
    if (a_above == b_above) continue;
    // The edge crosses the horizontal line through p; is the crossing to the right of p?
    const int o = orient2d(a, b, p);
    if ((b.y() > a.y()) ? o > 0 : o < 0) inside = !inside;
  }
  return inside;
}

}  // namespace

void validate_boundary(const BoundaryMesh& bm) {
  const std::size_t ne = bm.edges.size();
  if (ne == 0) return;
  // Bucket the edges on a uniform grid about one average edge long, then test pairs per cell.
  double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY, total = 0;
  for (const BoundaryEdge& e : bm.edges) {
    for (Index v : {e.a, e.b}) {
      xmin = std::min(xmin, bm.points[v].x()), xmax = std::max(xmax, bm.points[v].x());
      ymin = std::min(ymin, bm.points[v].y()), ymax = std::max(ymax, bm.points[v].y());
    }
    total += (bm.points[e.b] - bm.points[e.a]).norm();
  }
  // Cells about one average edge long; only occupied cells are stored, as (cell, edge) pairs sorted by
  // cell (a dense grid would hold ~(n / pi)^2 empty cells for a circle of n edges). Long edges cover
  // many cells: the cell grows until the pairs number at most 16 per edge.
  double cell = std::max(total / static_cast<double>(ne), 1e-300);
  auto cell_range = [&](const Vec2& p, const Vec2& q, long& i0, long& i1, long& j0, long& j1) {
    const double lim = 1e15;  // cell indices stay exact in a double and an int64 key
    i0 = static_cast<long>(std::min((std::min(p.x(), q.x()) - xmin) / cell, lim));
    i1 = static_cast<long>(std::min((std::max(p.x(), q.x()) - xmin) / cell, lim));
    j0 = static_cast<long>(std::min((std::min(p.y(), q.y()) - ymin) / cell, lim));
    j1 = static_cast<long>(std::min((std::max(p.y(), q.y()) - ymin) / cell, lim));
  };
  auto count_pairs = [&] {
    double pairs = 0;
    for (const BoundaryEdge& e : bm.edges) {
      long i0, i1, j0, j1;
      cell_range(bm.points[e.a], bm.points[e.b], i0, i1, j0, j1);
      pairs += static_cast<double>(i1 - i0 + 1) * static_cast<double>(j1 - j0 + 1);
    }
    return pairs;
  };
  while (count_pairs() > 16.0 * static_cast<double>(ne)) cell *= 2;
  const long nx = static_cast<long>(std::min((xmax - xmin) / cell, 1e15)) + 1;
  std::vector<std::pair<std::int64_t, Index>> pairs;
  for (std::size_t k = 0; k < ne; ++k) {
    long i0, i1, j0, j1;
    cell_range(bm.points[bm.edges[k].a], bm.points[bm.edges[k].b], i0, i1, j0, j1);
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) pairs.emplace_back(static_cast<std::int64_t>(j) * nx + i, static_cast<Index>(k));
  }
  std::sort(pairs.begin(), pairs.end());
  // The occupied cells in row-major order, each a run of edge ids (ascending) in edge_ids.
  std::vector<Index> edge_ids(pairs.size());
  std::vector<std::size_t> cell_start;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (k == 0 || pairs[k].first != pairs[k - 1].first) cell_start.push_back(k);
    edge_ids[k] = pairs[k].second;
  }
  cell_start.push_back(pairs.size());
  auto loop_name = [&](Index edge) { return bm.loop_names[bm.piece2loop[bm.edges[edge].piece]]; };
  for (std::size_t cell_id = 0; cell_id + 1 < cell_start.size(); ++cell_id) {
    const std::span<const Index> bucket(edge_ids.data() + cell_start[cell_id],
                                        cell_start[cell_id + 1] - cell_start[cell_id]);
    for (std::size_t u = 0; u < bucket.size(); ++u) {
      for (std::size_t w = u + 1; w < bucket.size(); ++w) {
        const BoundaryEdge& e = bm.edges[bucket[u]];
        const BoundaryEdge& f = bm.edges[bucket[w]];
        const Vec2 &a = bm.points[e.a], &b = bm.points[e.b], &c = bm.points[f.a], &d = bm.points[f.b];
        bool bad;
        if (e.b == f.a || e.a == f.b) {
          // Consecutive edges (p, q), (q, r) meet at q only, unless r folds back along p -> q.
          const bool e_first = (e.b == f.a);
          const Vec2& p = e_first ? a : c;
          const Vec2& q = e_first ? b : d;
          const Vec2& r = e_first ? d : b;
          auto less = [](const Vec2& s1, const Vec2& s2) { return s1.x() < s2.x() || (s1.x() == s2.x() && s1.y() < s2.y()); };
          bad = (e.a == f.b && e.b == f.a) || (orient2d(p, q, r) == 0 && less(p, q) == less(r, q));
        } else {
          bad = segments_meet(a, b, c, d) || a == c || a == d || b == c || b == d;
        }
        if (bad) {
          const std::string n1 = loop_name(bucket[u]), n2 = loop_name(bucket[w]);
          const Vec2 where = 0.5 * (a + b);
          if (n1 == n2) {
            REBAY_FAIL("curve '" << n1 << "' intersects or touches itself near (" << where.x() << ", "
                                 << where.y() << ")");
          }
          REBAY_FAIL("curves '" << n1 << "' and '" << n2 << "' intersect or touch near ("
                                << where.x() << ", " << where.y() << ")");
        }
      }
    }
  }
  // Holes: inside the outer boundary, outside each other (the boundaries do not cross, so one
  // vertex of each hole decides).
  const Index nloops = static_cast<Index>(bm.loop_names.size());
  std::vector<Index> first_vertex(nloops, kNone);
  for (const BoundaryEdge& e : bm.edges)
    if (first_vertex[bm.piece2loop[e.piece]] == kNone) first_vertex[bm.piece2loop[e.piece]] = e.a;
  for (Index h = 1; h < nloops; ++h) {
    const Vec2& p = bm.points[first_vertex[h]];
    REBAY_CHECK(inside_loop(bm, 0, p), "hole '" << bm.loop_names[h] << "' lies outside the outer boundary '"
                                                << bm.loop_names[0] << "'");
    for (Index o = 1; o < nloops; ++o) {
      if (o == h) continue;
      REBAY_CHECK(!inside_loop(bm, o, p), "hole '" << bm.loop_names[h] << "' lies inside hole '"
                                                  << bm.loop_names[o] << "'; holes must not overlap or nest");
    }
  }
}

}  // namespace rebay
