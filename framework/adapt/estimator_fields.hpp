// The estimators as size-field providers on the SizeFieldRegistry (issue 6): "hessian" and
// "loehner" (adapt/error_estimator.hpp). Their factories capture the current solution (a
// SolutionSnapshot), so the adaptive loop re-registers them each cycle with add_or_replace and then
// creates the next cycle's field like any other: registry.create(table, context), which validates
// the keys and applies the common modifiers (hmin, hmax, gradation).
//
// Without a snapshot (`rebay fields`, or the name used in [size]) the providers are listed, and
// creating one is an Error saying that they need a flow solution.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "adapt/error_estimator.hpp"
#include "adapt/point_locator.hpp"
#include "size/registry.hpp"

namespace rebay {

// A nodal size on a triangle mesh, interpolated linearly in each triangle (nearest triangle outside).
// A query exactly at a node returns its value from a hash of the node positions, without a point
// location (the adaptive loop queries the new target at the vertices of the mesh it was estimated on).
class NodalSizeField final : public SizeField {
 public:
  NodalSizeField(Mesh2 mesh, std::vector<double> h, std::string name);
  double size(const Vec2& x) const override;
  std::string name() const override { return name_; }
  double lipschitz_bound() const override { return lipschitz_; }  // exact for the interpolant

  const Mesh2& mesh() const { return mesh_; }
  const std::vector<double>& nodal_sizes() const { return h_; }

 private:
  Mesh2 mesh_;
  std::vector<double> h_;
  std::string name_;
  std::unique_ptr<PointLocator> locator_;
  std::unordered_map<std::uint64_t, Index> node_of_;  // position hash -> a node there (verified)
  double lipschitz_ = 0.0;
};

// The current solution as the estimators see it: nodal sensor values and their reference scales.
struct SolutionSnapshot {
  Mesh2 mesh;
  std::map<std::string, std::vector<double>> sensors;
  std::map<std::string, double> scales;
  std::vector<double> upper_bound;  // per point: the largest h allowed (empty: none)
};

// What the last created estimator field computed (for the outputs: indicator, target h, counts).
struct EstimateRecord {
  std::string estimator;
  SizeEstimate estimate;
};

// Registers (add_or_replace) "hessian" and "loehner". `record`, if given, receives each estimate.
void register_estimators(SizeFieldRegistry& registry, std::shared_ptr<const SolutionSnapshot> snapshot,
                         std::shared_ptr<EstimateRecord> record = nullptr);

}  // namespace rebay
