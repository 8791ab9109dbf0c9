#include "mesh/mesh3.hpp"

namespace rebay {

std::vector<Index> Mesh3::point_markers() const {
  std::vector<Index> markers(points.size(), kNone);
  for (Index f = 0; f < num_boundary_faces(); ++f) {
    for (int j = 0; j < 3; ++j) {
      Index& m = markers[bface2vert[3 * f + j]];
      if (m == kNone) m = bface2marker[f];
    }
  }
  return markers;
}

}  // namespace rebay
