// The meshing pipeline shared by `rebay mesh`, `rebay solve` and `rebay run`: size field from the
// case, the predicted cell count check, Rebay's generator, quality, and the mesh outputs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "mesh/mesh2.hpp"
#include "quality/quality.hpp"
#include "rebay/mesher.hpp"
#include "size/registry.hpp"

namespace rebay {

struct MeshedDomain {
  PlanarMesh mesh;
  Mesh2 mesh2;
  SizeFieldPtr size;
  MesherStats stats;
  QualityReport quality;
  double seconds = 0;  // meshing, output excluded
};

// The size-field context of a domain: its boundary curves (sampled) and bounding box.
SizeFieldContext size_context(const Domain& domain, const std::filesystem::path& base_dir);

// The closed polygons of the domain (outer boundary and holes; curved pieces sampled at 128 points),
// over which the predicted cell count integrates.
std::vector<BoundaryPolyline> domain_polygons(const Domain& domain);

// A registry with every built-in provider (and the plug-ins the case loads through them).
SizeFieldRegistry make_registry();

// options.progress, if set, is called as points are inserted.
MeshedDomain mesh_domain(const Domain& domain, const ParamTable& size_table, const std::filesystem::path& base_dir,
                         const MesherOptions& options, double max_cells);

// Writes OUT_DIR/mesh.vtu (cell data quality, point data boundary_marker), OUT_DIR/quality.json and
// the extra formats asked for (su2, msh), and with `previews` a PNG picture (mesh.png).
// Writes the mesh files of `formats`, mesh.png (if previews) and quality.json; returns the mesh files written.
std::vector<std::filesystem::path> write_mesh_outputs(const std::filesystem::path& out_dir, const MeshedDomain& meshed,
                                                      const std::vector<std::string>& formats, bool previews);

std::string mesh_summary(const MeshedDomain& meshed);

}  // namespace rebay
