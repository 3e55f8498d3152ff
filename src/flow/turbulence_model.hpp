// A turbulence model as the flow job sees it (docs/turbulence.md). [flow.turbulence] model
// names it; the model registers itself with TurbulenceRegistry from its own part (turbulence/),
// adds its stage to the flow solver's outer iterations and sets the flow's eddy viscosity. The
// job asks it for its output fields, its checkpoint state and its summary figures.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "flow/linear_solver.hpp"
#include "flow/transport_stencil.hpp"
#include "io/checkpoint.hpp"

namespace carena {
class Summary;
}

namespace carena::flow {

class FlowSolver;

/// The [flow.turbulence] settings common to the models.
struct TurbulenceSpec {
  std::string model = "none";
  double intensity = 1e-3;                                ///< free-stream sqrt(2k/3) / |U_inf|
  double viscosity_ratio = 0.1;                           ///< free-stream nu_t / nu
  Eigen::Vector3d freestream = Eigen::Vector3d::UnitX();  ///< U_inf [m/s]
  ConvectionScheme scheme = ConvectionScheme::FirstOrderUpwind;  ///< of the model's equations
  LinearSolverSettings solver{.ksp = "bcgs", .pc = "bjacobi", .max_iterations = 200};
};

class TurbulenceModel {
 public:
  static constexpr const char* registry_kind = "turbulence model";
  virtual ~TurbulenceModel() = default;

  /// A per-point field for the VTK output (one value per stored point of the flow's layout).
  struct Field {
    std::string name;
    const std::vector<double>* values = nullptr;
  };
  virtual std::vector<Field> output_fields() const = 0;
  /// What the next step depends on beyond the flow's own state ("turbulence/<name>"), so that
  /// a resumed run reproduces the uninterrupted one.
  virtual void save(io::Checkpoint& checkpoint) const = 0;
  /// Restores what save() wrote (after the flow solver's restore: the eddy viscosity is
  /// recomputed from the restored fields); carena::Error naming file and dataset.
  virtual void restore(const io::Checkpoint& checkpoint) = 0;
  /// The settings the saved state depends on, for the checkpoint's configuration hash.
  virtual std::string state_text() const = 0;
  /// Headline figures into summary.json (collective).
  virtual void report(Summary& summary) const = 0;
};

using TurbulenceRegistry = Registry<TurbulenceModel, FlowSolver&, const TurbulenceSpec&>;

}  // namespace carena::flow
