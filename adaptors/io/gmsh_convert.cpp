// GmshMesh -> boundary curves, Mesh2, Mesh3 (declared in gmsh_reader.hpp).
#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "io/gmsh_reader.hpp"
#include "io/mesh_import.hpp"

namespace rebay {

namespace {

std::string where(const GmshMesh& msh) {
  std::string s = msh.path.string();
  if (msh.elements_line > 0) {
    s += ':';
    s += std::to_string(msh.elements_line);
  }
  return s;
}

// Markers of boundary elements: one per physical group (or per entity without a group), ordered by
// physical tag, then entity.
struct MarkerTable {
  std::vector<Index> elem2marker;
  std::vector<std::string> names;
};

MarkerTable markers_of(const GmshMesh& msh, const GmshElements& elems, int per, int dim) {
  const std::size_t n = elems.size(per);
  std::map<std::pair<int, int>, Index> key2marker;  // (physical, entity if physical == 0)
  for (std::size_t e = 0; e < n; ++e) {
    const int phys = elems.elem2physical[e];
    key2marker.emplace(std::make_pair(phys == 0 ? INT32_MAX : phys, phys == 0 ? elems.elem2entity[e] : 0), 0);
  }
  MarkerTable t;
  for (auto& [key, m] : key2marker) {
    m = static_cast<Index>(t.names.size());
    const bool grouped = key.first != INT32_MAX;
    t.names.push_back(msh.marker_name(dim, grouped ? key.first : 0, grouped ? 0 : key.second));
  }
  t.elem2marker.resize(n);
  for (std::size_t e = 0; e < n; ++e) {
    const int phys = elems.elem2physical[e];
    t.elem2marker[e] = key2marker.at({phys == 0 ? INT32_MAX : phys, phys == 0 ? elems.elem2entity[e] : 0});
  }
  return t;
}

// Old node index -> compact index over the nodes used by `elem2vert`, in the file's node order.
std::vector<Index> compact_nodes(std::size_t num_nodes, const std::vector<Index>& elem2vert, Index& used) {
  std::vector<Index> old2new(num_nodes, kNone);
  for (Index v : elem2vert) old2new[static_cast<std::size_t>(v)] = 0;
  used = 0;
  for (Index& v : old2new)
    if (v == 0) v = used++;
  return old2new;
}

void check_planar(const GmshMesh& msh, const std::vector<Index>& old2new) {
  for (std::size_t i = 0; i < old2new.size(); ++i) {
    if (old2new[i] == kNone) continue;
    REBAY_CHECK(msh.nodes[i].z() == 0.0, msh.path.string() << ": node " << msh.node_tags[i] << " has z = "
                                                           << msh.nodes[i].z()
                                                           << "; a 2D mesh or boundary must lie in the plane z = 0");
  }
}

std::uint64_t pair_key(Index a, Index b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::max(a, b))) << 32) |
         static_cast<std::uint32_t>(std::min(a, b));
}

// Boundary elements of `per` vertices, remapped, duplicates (an element in two physical groups, as
// MSH 2.2 writes it) kept once with the first marker.
void boundary_elements(const GmshElements& elems, int per, const std::vector<Index>& elem2marker,
                       const std::vector<Index>& old2new, std::vector<Index>& b2vert, std::vector<Index>& b2marker,
                       const GmshMesh& msh) {
  std::set<std::vector<Index>> seen;
  const std::size_t n = elems.size(per);
  for (std::size_t e = 0; e < n; ++e) {
    std::vector<Index> v(static_cast<std::size_t>(per));
    for (int j = 0; j < per; ++j) {
      const Index old = elems.elem2vert[e * static_cast<std::size_t>(per) + static_cast<std::size_t>(j)];
      v[static_cast<std::size_t>(j)] = old2new[static_cast<std::size_t>(old)];
      REBAY_CHECK(v[static_cast<std::size_t>(j)] != kNone,
                  msh.path.string() << ": boundary element " << elems.elem2tag[e] << " uses node "
                                    << msh.node_tags[static_cast<std::size_t>(old)] << ", which no "
                                    << (per == 2 ? "triangle" : "tetrahedron") << " uses");
    }
    std::vector<Index> key = v;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    b2vert.insert(b2vert.end(), v.begin(), v.end());
    b2marker.push_back(elem2marker[e]);
  }
}

// Views -> fields over the kept nodes (old2new) or the domain elements (by element tag).
void views_to_fields(const GmshMesh& msh, const std::vector<Index>& old2new, Index num_points,
                     const GmshElements& cells, MeshFields& fields) {
  std::unordered_map<std::int64_t, Index> node_tag2new, cell_tag2index;
  for (std::size_t i = 0; i < old2new.size(); ++i)
    if (old2new[i] != kNone) node_tag2new.emplace(msh.node_tags[i], old2new[i]);
  for (std::size_t c = 0; c < cells.elem2tag.size(); ++c) cell_tag2index.emplace(cells.elem2tag[c], static_cast<Index>(c));
  const auto num_cells = static_cast<Index>(cells.elem2tag.size());

  for (const GmshView& view : msh.views) {
    const auto& tag2index = view.on_nodes ? node_tag2new : cell_tag2index;
    const Index n = view.on_nodes ? num_points : num_cells;
    std::vector<double> values(static_cast<std::size_t>(n) * static_cast<std::size_t>(view.components));
    std::vector<char> have(static_cast<std::size_t>(n), 0);
    Index covered = 0;
    for (std::size_t k = 0; k < view.tags.size(); ++k) {
      const auto it = tag2index.find(view.tags[k]);
      if (it == tag2index.end()) continue;  // a node not kept, or an element that is no domain cell
      if (!have[static_cast<std::size_t>(it->second)]) ++covered;
      have[static_cast<std::size_t>(it->second)] = 1;
      for (int c = 0; c < view.components; ++c)
        values[static_cast<std::size_t>(it->second) * static_cast<std::size_t>(view.components) + static_cast<std::size_t>(c)] =
            view.values[k * static_cast<std::size_t>(view.components) + static_cast<std::size_t>(c)];
    }
    if (covered == 0 && !view.on_nodes) continue;  // a view on boundary elements only
    REBAY_CHECK(covered == n, msh.path.string() << ": view '" << view.name << "' gives values at " << covered << " of the "
                                                << n << (view.on_nodes ? " nodes" : " cells")
                                                << " of the mesh; it must cover all of them");
    Field f{view.name, view.components, std::move(values)};
    (view.on_nodes ? fields.point_fields : fields.cell_fields).push_back(std::move(f));
  }
}

}  // namespace

BoundaryCurves2 gmsh_boundary_curves(const GmshMesh& msh) {
  REBAY_CHECK(msh.elements_line > 0, msh.path.string() << ": the file has no $Elements section; a boundary needs the "
                                                          "curves meshed in 1D (gmsh -1)");
  REBAY_CHECK(!msh.lines.elem2vert.empty(),
              where(msh) << ": the $Elements section has no 1D elements (2-node lines); a boundary needs the curves "
                            "meshed in 1D, e.g. 'gmsh -1 -format msh41 geometry.geo' with Physical Curve(\"wall\") = {...}");
  const MarkerTable markers = markers_of(msh, msh.lines, 2, 1);
  Index used = 0;
  const std::vector<Index> old2new = compact_nodes(msh.nodes.size(), msh.lines.elem2vert, used);
  check_planar(msh, old2new);

  BoundaryCurves2 out;
  out.marker_names = markers.names;
  out.points.resize(static_cast<std::size_t>(used));
  std::vector<std::int64_t> new2tag(static_cast<std::size_t>(used));
  for (std::size_t i = 0; i < old2new.size(); ++i) {
    if (old2new[i] == kNone) continue;
    out.points[static_cast<std::size_t>(old2new[i])] = Vec2(msh.nodes[i].x(), msh.nodes[i].y());
    new2tag[static_cast<std::size_t>(old2new[i])] = msh.node_tags[i];
  }

  // Edges, deduplicated, and the (up to two) edges at each point.
  std::vector<Index> edge2vert, edge2marker;
  std::unordered_map<std::uint64_t, Index> seen;
  for (std::size_t e = 0; e < msh.lines.size(2); ++e) {
    const Index a = old2new[static_cast<std::size_t>(msh.lines.elem2vert[2 * e])];
    const Index b = old2new[static_cast<std::size_t>(msh.lines.elem2vert[2 * e + 1])];
    REBAY_CHECK(a != b, msh.path.string() << ": line element " << msh.lines.elem2tag[e] << " has both ends at node "
                                          << new2tag[static_cast<std::size_t>(a)]);
    if (!seen.emplace(pair_key(a, b), static_cast<Index>(edge2marker.size())).second) continue;
    edge2vert.insert(edge2vert.end(), {a, b});
    edge2marker.push_back(markers.elem2marker[e]);
  }
  const auto ne = static_cast<Index>(edge2marker.size());
  std::vector<Index> vert2edges(2 * static_cast<std::size_t>(used), kNone);
  std::vector<int> degree(static_cast<std::size_t>(used), 0);
  for (Index e = 0; e < ne; ++e) {
    for (int j = 0; j < 2; ++j) {
      const Index v = edge2vert[2 * static_cast<std::size_t>(e) + static_cast<std::size_t>(j)];
      int& d = degree[static_cast<std::size_t>(v)];
      if (d < 2) vert2edges[2 * static_cast<std::size_t>(v) + static_cast<std::size_t>(d)] = e;
      ++d;
    }
  }
  for (Index v = 0; v < used; ++v) {
    const int d = degree[static_cast<std::size_t>(v)];
    REBAY_CHECK(d == 2, msh.path.string() << ": node " << new2tag[static_cast<std::size_t>(v)] << " at ("
                                          << out.points[static_cast<std::size_t>(v)].x() << ", "
                                          << out.points[static_cast<std::size_t>(v)].y() << ") is the end of " << d
                                          << " boundary edge" << (d == 1 ? "" : "s")
                                          << "; the 1D mesh must be closed curves (each node on exactly 2 edges)");
  }

  // Walk the loops.
  std::vector<char> done(static_cast<std::size_t>(ne), 0);
  for (Index start = 0; start < ne; ++start) {
    if (done[static_cast<std::size_t>(start)]) continue;
    std::vector<Index> loop, loop_markers;
    Index e = start;
    Index v = edge2vert[2 * static_cast<std::size_t>(start)];
    while (!done[static_cast<std::size_t>(e)]) {
      done[static_cast<std::size_t>(e)] = 1;
      loop.push_back(v);
      loop_markers.push_back(edge2marker[static_cast<std::size_t>(e)]);
      const Index a = edge2vert[2 * static_cast<std::size_t>(e)], b = edge2vert[2 * static_cast<std::size_t>(e) + 1];
      v = (v == a) ? b : a;  // the edge's other end
      const Index e0 = vert2edges[2 * static_cast<std::size_t>(v)], e1 = vert2edges[2 * static_cast<std::size_t>(v) + 1];
      e = (e0 == e) ? e1 : e0;
    }
    out.loop2vert.push_back(std::move(loop));
    out.loop_edge2marker.push_back(std::move(loop_markers));
  }
  return out;
}

BoundaryCurves2 read_gmsh_boundary(const std::filesystem::path& path) { return gmsh_boundary_curves(read_gmsh(path)); }

Mesh2 gmsh_to_mesh2(const GmshMesh& msh, MeshFields* fields) {
  REBAY_CHECK(msh.tets.elem2vert.empty(), msh.path.string() << " is a 3D mesh (it has tetrahedra); a 2D mesh is needed");
  REBAY_CHECK(!msh.triangles.elem2vert.empty(),
              where(msh) << ": the file has no triangles (3-node triangles, type 2); a 2D mesh is needed"
                         << (msh.lines.elem2vert.empty() ? "" : " (for a boundary, read it as geometry)"));
  Index used = 0;
  const std::vector<Index> old2new = compact_nodes(msh.nodes.size(), msh.triangles.elem2vert, used);
  check_planar(msh, old2new);
  Mesh2 mesh;
  mesh.points.resize(static_cast<std::size_t>(used));
  for (std::size_t i = 0; i < old2new.size(); ++i)
    if (old2new[i] != kNone) mesh.points[static_cast<std::size_t>(old2new[i])] = Vec2(msh.nodes[i].x(), msh.nodes[i].y());
  mesh.tri2vert.reserve(msh.triangles.elem2vert.size());
  for (Index v : msh.triangles.elem2vert) mesh.tri2vert.push_back(old2new[static_cast<std::size_t>(v)]);

  if (!msh.lines.elem2vert.empty()) {
    const MarkerTable markers = markers_of(msh, msh.lines, 2, 1);
    mesh.marker_names = markers.names;
    boundary_elements(msh.lines, 2, markers.elem2marker, old2new, mesh.bedge2vert, mesh.bedge2marker, msh);
    io::check_and_orient(mesh, msh.path);
  } else {
    io::check_and_orient(mesh, msh.path);
    io::derive_boundary(mesh, {});
  }
  if (fields != nullptr) views_to_fields(msh, old2new, mesh.num_points(), msh.triangles, *fields);
  return mesh;
}

Mesh3 gmsh_to_mesh3(const GmshMesh& msh, MeshFields* fields) {
  REBAY_CHECK(!msh.tets.elem2vert.empty(),
              where(msh) << ": the file has no tetrahedra (4-node tetrahedra, type 4); a 3D mesh is needed");
  Index used = 0;
  const std::vector<Index> old2new = compact_nodes(msh.nodes.size(), msh.tets.elem2vert, used);
  Mesh3 mesh;
  mesh.points.resize(static_cast<std::size_t>(used));
  for (std::size_t i = 0; i < old2new.size(); ++i)
    if (old2new[i] != kNone) mesh.points[static_cast<std::size_t>(old2new[i])] = msh.nodes[i];
  mesh.tet2vert.reserve(msh.tets.elem2vert.size());
  for (Index v : msh.tets.elem2vert) mesh.tet2vert.push_back(old2new[static_cast<std::size_t>(v)]);
  if (!msh.triangles.elem2vert.empty()) {
    const MarkerTable markers = markers_of(msh, msh.triangles, 3, 2);
    mesh.marker_names = markers.names;
    boundary_elements(msh.triangles, 3, markers.elem2marker, old2new, mesh.bface2vert, mesh.bface2marker, msh);
    io::check_and_orient(mesh, msh.path);
  } else {
    io::check_and_orient(mesh, msh.path);
    io::derive_boundary(mesh, {});
  }
  if (fields != nullptr) views_to_fields(msh, old2new, mesh.num_points(), msh.tets, *fields);
  return mesh;
}

}  // namespace rebay
