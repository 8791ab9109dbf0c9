#include "mesh/mesh2.hpp"

namespace rebay {

std::vector<Index> Mesh2::point_markers() const {
  std::vector<Index> markers(points.size(), kNone);
  for (Index e = 0; e < num_boundary_edges(); ++e) {
    for (int j = 0; j < 2; ++j) {
      Index& m = markers[bedge2vert[2 * e + j]];
      if (m == kNone) m = bedge2marker[e];
    }
  }
  return markers;
}

}  // namespace rebay
