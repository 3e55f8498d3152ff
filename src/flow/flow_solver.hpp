// The incompressible Navier-Stokes solver on structured blocks (docs/numerics.md): BDF2 in
// time (BDF1 on the first step), implicit momentum (Picard-linearized convection), projection
// for the pressure, outer (non-linear) iterations per time step until the momentum residual has
// dropped by `outer_tolerance` relative to the first outer iteration, or `max_outer` iterations.
// Each outer iteration is a carena::Stages sequence (convecting velocity, momentum, pressure), so
// turbulence or level-set transport can insert their own stage.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/stages.hpp"
#include "core/timers.hpp"
#include "flow/boundary.hpp"
#include "flow/geometry.hpp"
#include "flow/linear_solver.hpp"
#include "flow/momentum.hpp"
#include "flow/overset_rows.hpp"
#include "flow/projection.hpp"
#include "flow/shared_matrix_solver.hpp"
#include "io/checkpoint.hpp"
#include "overset/lagged_assembler.hpp"

namespace carena::flow {

/// Where a rigid motion has its blocks at one time: the point built at x0 is at
/// x = origin + rotation (x0 - c0) and moves at velocity + angular_velocity x (x - origin).
struct RigidPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();            ///< where the centre c0 is [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< of the centre [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s], inertial axes
};

/// A rigid motion computed as the run goes (a body moved by its equations of motion,
/// flow::BodyCoupling), in place of a prescribed one. The solver calls advance() once per step,
/// before it places the grid at that step's new time, then asks for the pose there.
class MotionDriver {
 public:
  virtual ~MotionDriver() = default;
  /// The step to t_next begins: the motion is predicted (or otherwise known) up to t_next.
  virtual void advance(double t_next) = 0;
  /// The pose at time t, which must be the last time advance() reached (or the start time
  /// before the first step): a computed motion is not known at other times.
  virtual RigidPose pose(double t) const = 0;
  /// Whether a plane of unit normal n (grid axes as built) stays where it is under the motion
  /// (rotations about n, translations within the plane): a symmetry plane it carries must.
  virtual bool keeps_normal(const Eigen::Vector3d& n) const = 0;
  /// Whether pose() answers for any time (a motion known in advance): the lagged assembly may
  /// then foresee the next step's positions.
  virtual bool function_of_time() const { return false; }
};

/// A rigid motion of the whole grid, or of its moving blocks (docs/numerics.md, moving grids).
/// Prescribed: the points built at x0 sit at x(t) = c0 + V t + R(omega t) (x0 - c0) and move
/// at xdot = V + omega x (x - c0 - V t). With a `driver`, the driver's poses instead. Walls
/// move with the grid (their `velocity` is relative to it); inflow and far-field velocities are
/// those of the fluid in the inertial frame.
struct GridMotion {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< V [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< omega [rad/s]
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();            ///< c0, rotation centre at t = 0
  std::shared_ptr<MotionDriver> driver;  ///< a computed motion (V and omega then unused)
  bool moving() const { return driver || !velocity.isZero(0.0) || !angular_velocity.isZero(0.0); }
  /// Whether the positions are a function of time alone (not computed as the run goes).
  bool prescribed() const { return !driver || driver->function_of_time(); }
  /// The pose at time t (origin: where the centre c0 is).
  RigidPose pose(double t) const {
    if (driver) return driver->pose(t);
    RigidPose q;
    q.rotation = rotation(t);
    q.origin = origin(t);
    q.velocity = velocity;
    q.angular_velocity = angular_velocity;
    return q;
  }
  /// Whether a plane of unit normal n that the motion carries stays in its plane.
  bool keeps_normal(const Eigen::Vector3d& n) const {
    if (driver) return driver->keeps_normal(n);
    return angular_velocity.cross(n).norm() <= 1e-12 * angular_velocity.norm() &&
           std::abs(velocity.dot(n)) <= 1e-12 * velocity.norm();
  }
  Eigen::Matrix3d rotation(double t) const;
  Eigen::Vector3d origin(double t) const {
    return driver ? driver->pose(t).origin : Eigen::Vector3d(centre + velocity * t);
  }
  /// Where the point built at x0 is at time t.
  Eigen::Vector3d position(const Eigen::Vector3d& x0, double t) const {
    if (driver) {
      const RigidPose q = driver->pose(t);
      return q.origin + q.rotation * (x0 - centre);
    }
    return origin(t) + rotation(t) * (x0 - centre);
  }
  /// Grid velocity at the current position x at time t.
  Eigen::Vector3d point_velocity(const Eigen::Vector3d& x, double t) const {
    if (driver) {
      const RigidPose q = driver->pose(t);
      return q.velocity + q.angular_velocity.cross(x - q.origin);
    }
    return velocity + angular_velocity.cross(x - origin(t));
  }
};

struct FlowSettings {
  double nu = 1e-2;  ///< kinematic viscosity (1/Re in dimensionless form)
  double dt = 1e-2;  ///< the time step; with cfl > 0 the first and the largest one
  /// Target Courant number dt sum_j |U^j| / J (index space, the largest over the points); 0
  /// keeps dt fixed. The step then grows by at most `dt_growth` per step (BDF2 with variable
  /// steps is zero-stable for ratios below 1 + sqrt 2).
  double cfl = 0.0;
  double dt_growth = 1.2;
  ConvectionScheme scheme = ConvectionScheme::SecondOrderUpwind;
  int max_outer = 10;
  double outer_tolerance = 1e-3;
  /// Pressure corrections per outer iteration. Above 1, PISO-type (Issa 1986): each later one
  /// first moves the interior velocity by one Jacobi step on the momentum rows from the
  /// corrected velocity and pressure (the residual the corrections left: the rows' convection
  /// and diffusion, the neighbours, of their moves), then corrects again. Not with the
  /// conservative overset coupling.
  int pressure_correctors = 1;
  /// A speed above this (or a NaN/Inf anywhere) means the run has diverged: it stops with the
  /// step, block, point and value.
  double velocity_limit = 1e4;
  /// Start each step's outer iterations from the linear extrapolation of the last two time
  /// levels instead of the last one: the velocity always, the pressure after a step that
  /// converged. The outer tolerance stays relative to the residual of the last step's fields.
  bool extrapolate = true;
  /// Time scale of the Rhie-Chow coefficient a_rc = dt_rc / 1.5 (0: dt, the largest step).
  /// Fixed for a run, so that the converged spatial operator does not change with the step.
  double rhie_chow_dt = 0.0;
  GridMotion motion;
  /// The grid blocks (by index) the motion moves; empty: every block. Blocks moving relative
  /// to others need overset grids (assembled again at every step's positions) and may carry
  /// only walls and overset boundaries.
  std::vector<int> moving_blocks;
  /// Further rigid motions, each of its own blocks (overset grids: they move relative to each
  /// other and to `motion`'s), e.g. a rudder grid turning on a hull that the flow moves.
  struct BlockMotion {
    GridMotion motion;
    std::vector<int> blocks;  ///< grid block indices
    /// The motion this one hangs on (0: `motion`, k: more_motions[k - 1]; -1: the inertial
    /// frame): a moment centre of its walls moves with that root's blocks.
    int parent = -1;
  };
  std::vector<BlockMotion> more_motions;
  /// Overset grids (used when some block has an Overset patch).
  OversetSettings overset;
  /// A step's later outer iterations keep the first one's ILU factors (lag_preconditioner): on
  /// the 3D cavity the same iteration counts at 0.95 of the step's time at 1M points
  /// (docs/numerics.md, cost).
  LinearSolverSettings momentum{.ksp = "bcgs",
                                .pc = "bjacobi",
                                .max_iterations = 200,
                                .lag_preconditioner = true,
                                .fused = true};
  /// BoomerAMG with HMIS coarsening, ext+i interpolation and, on grids without overset rows,
  /// interpolation of at most 4 entries a row, the one-way smoother and on 3D
  /// grids lexicographic relaxation and aggressive coarsening on the finest level (two paths)
  /// (with_amg_choices): on the 3D cavity its operator complexity stays at 1.5 to 1.8 from 15.6k to
  /// 1M points (PETSc's defaults: 3.2 to 4.6) at 5 to 7 iterations (docs/numerics.md, cost).
  LinearSolverSettings pressure{.ksp = "gmres",
                                .pc = "hypre",
                                .max_iterations = 200,
                                .amg_coarsening = "HMIS",
                                .amg_interpolation = "ext+i",
                                .amg_max_interpolation = -1,
                                .amg_aggressive_levels = -1,
                                .amg_aggressive_paths = 2,
                                .amg_smoother = "auto",
                                .amg_relaxation_order = "auto"};
};

/// Linear solves of the momentum and pressure equations that did not go as set (LinearSolver's
/// counts, summed over the solvers, since the solver was constructed).
struct LinearSolveCounts {
  long unconverged = 0;  ///< stopped at max_iterations short of their tolerance
  long breakdowns = 0;   ///< BiCGStab broke down, GMRES took over
  long rebuilt = 0;      ///< a kept momentum preconditioner rebuilt and the solve redone
};

struct StepReport {
  long step = 0;
  double time = 0.0;
  double dt = 0.0;
  double cfl = 0.0;  ///< Courant number of the step, with the velocity at its start
  int outer = 0;
  double momentum_residual = 0.0;    ///< last outer iteration, relative to the first
  double continuity_residual = 0.0;  ///< max |div U| before the last projection
  int momentum_iterations = 0;       ///< linear iterations, all components, last outer iteration
  int pressure_iterations = 0;
  /// The largest residual other stages reported (report_residual: the turbulence equations),
  /// last outer iteration, relative as the momentum residual is.
  double other_residual = 0.0;
  /// Overset grids: the inner fringes' net mass flux relative to their through-flow, as the
  /// continuity equations see it, and before the conservative correction (FringeBalance).
  double fringe_imbalance = 0.0;
  double fringe_imbalance_uncorrected = 0.0;
};

class FlowSolver {
 public:
  FlowSolver(const grid::Block& block, std::vector<BoundaryCondition> conditions,
             FlowSettings settings);
  /// Every block of the grid, joined through its point-matched interfaces (flow::Layout); with
  /// a distribution, this rank's blocks (every rank constructs and steps its solver together:
  /// the linear solves, exchanges and norms are collective).
  FlowSolver(const grid::Grid& grid, std::vector<BoundaryCondition> conditions,
             FlowSettings settings, const Distribution& distribution = {});

  void set_initial(const VectorFunction& velocity, const ScalarFunction& pressure, double t0);
  /// A momentum source evaluated at t^(n+1) at every point each step (manufactured solutions).
  void set_source_function(VectorFunction source) { source_function_ = std::move(source); }
  /// Per-point momentum source S_c (e.g. propeller body force), added to the function's.
  std::array<std::vector<double>, 3>& source() { return source_; }
  /// The eddy viscosity nu_t of every stored point (a turbulence model's; copies are taken from
  /// their owners). The momentum equations then carry the effective-viscosity stress
  /// div((nu + nu_t)(grad u + grad u^T)): the first part implicit as before, with the viscosity
  /// per point, the second, sum_k d(nu_t)/dx_k du_k/dx_c, explicit from the latest iterate.
  void set_eddy_viscosity(const std::vector<double>& nu_t);
  /// nu + nu_t per stored point.
  const std::vector<double>& viscosity() const { return nu_; }

  /// Everything the next step depends on (fields at the two last time levels, the last step,
  /// the Rhie-Chow time scale, the outflow shift, step and time), so that a run restored from
  /// it continues exactly as the uninterrupted one. Arrays are "flow/<name>" of the stored
  /// points.
  void save(io::Checkpoint& checkpoint) const;
  /// Restores what save() wrote; carena::Error naming the file and dataset when one is missing
  /// or has another size (a different grid).
  void restore(const io::Checkpoint& checkpoint);

  /// One time step of at most `dt_limit` (a run ending at a given time passes what is left).
  /// After an exception the step is left half done (time levels rotated, grids placed): the
  /// solver is not to be stepped again; a run resumes from its last checkpoint.
  StepReport step(double dt_limit = std::numeric_limits<double>::infinity());
  /// Largest sum_j |U^j| / J over the points for the current velocity [1/s].
  double max_index_speed();

  const Geometry& geometry() const { return geo_; }
  /// The overset connectivity of the grid (empty without Overset patches) and its rows.
  const overset::Connectivity& connectivity() const { return connectivity_; }
  const OversetRows& overset() const { return overset_; }
  LinearSolveCounts linear_solve_counts() const;
  /// Whether the three momentum components are solved together (SharedMatrixSolver::applies).
  bool momentum_components_together() const { return shared_momentum_ != nullptr; }
  /// The regions the grids' inner fringes enclose (each balanced by itself in the fringe mass
  /// balance and the conservative correction: one per body or better grid a grid surrounds).
  int fringe_regions() const;
  /// Points a moving body uncovered (holes that became receptors or active), over the run.
  long uncovered_points() const { return uncovered_; }
  /// Of them, the holes that turned active at once (the body moved more than the fringe's depth
  /// in one step), filled from their neighbours.
  long uncovered_at_once() const { return uncovered_at_once_; }
  /// Whether blocks move relative to each other (the overset connectivity is assembled again
  /// every step).
  bool relative_motion() const { return !moving_.empty(); }
  /// A field of another part (a turbulence quantity at one time level) that every re-assembly
  /// carries onto the new fringes as it carries the velocity and the pressure: receptors from
  /// their donors, holes set to `hole_value`, points uncovered at once from their neighbours.
  /// The field must outlive the solver's steps.
  void carry_on_reassembly(std::vector<double>* field, double hole_value) {
    carried_.push_back({field, hole_value});
  }
  /// Called after every re-assembly, once the fields are carried (the part's matrix patterns and
  /// its wall distance change with the connectivity and the positions).
  void after_reassembly(std::function<void()> f) { after_reassembly_.push_back(std::move(f)); }
  /// Relative motion: steps whose connectivity came from the lagged assembly (foreseen) and
  /// steps assembled directly, over the run.
  long lagged_assemblies() const { return lagged_hits_; }
  /// Motions computed as the run goes (a body moved by the flow): lagged assemblies made for a
  /// forecast pose that reweighting refused (the step then assembled directly).
  long lagged_refused() const { return lagged_refused_; }
  /// Waits for a foreseen assembly still running and drops it (a run that stops early).
  void end_lagged_assembly();
  long direct_assemblies() const { return direct_assemblies_; }
  const Layout& layout() const { return geo_.layout(); }
  const BoundaryMap& boundaries() const { return bcs_; }
  const std::array<std::vector<double>, 3>& velocity() const { return u_; }
  const std::vector<double>& pressure() const { return p_; }
  double time() const { return time_; }
  long steps() const { return step_; }
  const FlowSettings& settings() const { return settings_; }
  /// Where a point of grid block `block` as built is now (the identity on a static grid).
  Eigen::Vector3d moved(const Eigen::Vector3d& x0, int block = 0) const {
    const int k = motion_of(block);
    return k >= 0 ? motions_[static_cast<std::size_t>(k)].position(x0, time_) : x0;
  }
  /// Where a point of the body that grid block `block` belongs to (its motion's root: a frame on
  /// a body belongs to the body) is now: a moment centre for walls of several motions.
  Eigen::Vector3d moved_with_root(const Eigen::Vector3d& x0, int block) const {
    int k = motion_of(block);
    while (k > 0 && settings_.more_motions[static_cast<std::size_t>(k - 1)].parent >= 0)
      k = settings_.more_motions[static_cast<std::size_t>(k - 1)].parent;
    return k >= 0 && motions_[static_cast<std::size_t>(k)].moving()
               ? motions_[static_cast<std::size_t>(k)].position(x0, time_)
               : x0;
  }
  /// The motion (0: settings().motion, k: more_motions[k - 1]) that moves grid block `block`,
  /// or -1 when it rests.
  int motion_of(int block) const {
    return block >= 0 && block < static_cast<int>(block_motion_.size())
               ? block_motion_[static_cast<std::size_t>(block)]
               : -1;
  }
  /// The block of the user's grid that grid block `block` was cut from (Distribution::origin;
  /// `block` itself when nothing was cut). Overset priorities and groups refer to those.
  int uncut_block(int block) const {
    return origin_.empty() ? block : origin_[static_cast<std::size_t>(block)].block;
  }
  /// Whether the motion moves grid block `block`.
  bool moves(int block) const { return motion_of(block) >= 0; }
  /// A stage's residual for this outer iteration, relative to its first outer iteration of
  /// the step (like the momentum residual): the outer iterations stop only when every
  /// reported residual is below the outer tolerance as well.
  void report_residual(double relative) {
    report_.other_residual = std::max(report_.other_residual, relative);
  }
  /// The step under way (valid inside step(), e.g. in an added stage): dt, BDF coefficients,
  /// t^(n+1), the convecting velocity U^j / J of this outer iteration (formed at its start,
  /// before the momentum solve), the viscosity.
  const MomentumInputs& step_inputs() const { return inputs_; }
  Stages& stages() { return stages_; }
  Timers& timers() { return timers_; }

 private:
  void update_contravariant();
  /// Overset grids moving relative to each other: the connectivity at the current positions,
  /// the matrices' new patterns, and (with `fill`) the receptors' values at every time level
  /// kept and values for the points a body uncovered.
  /// With a `next` time and lagged assembly on, the assembly for time `next` starts in its own
  /// thread before this returns.
  void reassemble(double t, bool fill, std::optional<double> next = std::nullopt);
  /// The blocks that move, as built, placed in `to` where the motion has them at time t; with a
  /// `forecast` (forecast_poses), a computed motion where its forecast pose has it.
  void place_moving_blocks(double t, grid::Grid& to,
                           const std::vector<RigidPose>* forecast = nullptr) const;
  /// Every motion's pose at a later time t, extrapolated quadratically in time from the last
  /// three placements (the rotation in the chart of the newest one); none before there are
  /// three.
  std::optional<std::vector<RigidPose>> forecast_poses(double t) const;
  /// Moves the grid to its position at time t and sets the grid velocity of every point.
  void place_grid(double t);
  /// Throws carena::NumericalError naming step, outer iteration, block, point (i, j, k),
  /// position and value when the fields hold a NaN/Inf or a speed above the limit.
  void check_fields(const char* where) const;
  void solve_momentum();
  void solve_pressure();
  /// PISO's explicit step between two pressure corrections (flow_solver_piso.cpp): the interior
  /// velocity moved by -D^-1 R, R = A (u - piso_start_) - piso_moved_ / a the momentum residual
  /// the corrections left, A the momentum rows of this outer iteration, D their diagonal, a the
  /// correction's coefficient.
  void neighbour_predictor(double a);
  /// The velocity the outer iteration's momentum solve left, the sum of its corrections' moves,
  /// and the velocity before the latest correction.
  std::array<std::vector<double>, 3> piso_start_, piso_moved_, piso_before_;
  /// stress_source_ = total_source_ + sum_k d(nu)/dx_k du_k/dx_c at the interior points.
  void add_transposed_stress();
  std::string block_name_;
  Geometry geo_;
  overset::Connectivity connectivity_;
  OversetRows overset_;
  overset::Assembler assembler_;
  /// Relative motion: the grid as built, the same placed where it is now (for the assembly),
  /// and per stored point whether it moves.
  grid::Grid built_, placed_;
  std::vector<char> moving_;
  /// Every motion (settings_.motion, then more_motions), the motion of each grid block (-1:
  /// rests), and with relative motion the stored points of each motion.
  std::vector<GridMotion> motions_;
  std::vector<int> block_motion_;
  std::vector<std::vector<char>> motion_points_;
  /// Sets motions_ and block_motion_ from the settings (the constructor's first step).
  void set_motions(std::size_t grid_blocks);
  /// Refuses what a computed motion or a further motion cannot carry: far fields when one
  /// computed motion moves the whole grid (`whole_grid`), symmetry planes that would leave
  /// their plane.
  void check_motions(bool whole_grid);
  /// The blocks cut for the ranks (Distribution): the overset assembly works on the uncut grid
  /// (built_, placed_, ahead_), each of whose blocks moves when its pieces move.
  std::vector<grid::BlockOrigin> origin_;
  std::vector<int> uncut_motion_;  ///< the motion of each uncut block (-1: rests)
  /// Lagged assembly (relative motion with [flow.overset] lagged): the assembler in its own
  /// thread, the grid placed at the time it assembles for, that time.
  std::unique_ptr<overset::LaggedAssembler> lagged_;
  grid::Grid ahead_;
  double lagged_time_ = 0.0;
  long lagged_hits_ = 0, direct_assemblies_ = 0, lagged_refused_ = 0;
  /// A computed motion among them: the lagged assembly runs for forecast poses, and the
  /// connectivity it gives is reweighted at the pose the step has (overset::reweight).
  bool computed_motion_ = false;
  bool lagged_forecast_ = false;  ///< the assembly running is for forecast poses
  struct Placement {
    double time = 0.0;
    std::vector<RigidPose> poses;  ///< of every motion
  };
  std::vector<Placement> placements_;  ///< the last three assemblies' placements, oldest first
  long uncovered_ = 0;  ///< points that were holes and are not (relative motion), all steps
  long uncovered_at_once_ = 0;
  struct Carried {
    std::vector<double>* field = nullptr;
    double hole_value = 0.0;
  };
  std::vector<Carried> carried_;
  std::vector<std::function<void()>> after_reassembly_;
  BoundaryMap bcs_;
  FlowSettings settings_;
  MomentumAssembler momentum_;
  std::unique_ptr<Projection> projection_;
  FringeRelaxation fringe_relax_;  ///< the closed faces' last fluxes (conservative overset)
  std::array<std::unique_ptr<LinearSolver>, 3> momentum_solvers_;
  /// The three components in one solve, where they share a matrix (SharedMatrixSolver::applies)
  std::unique_ptr<SharedMatrixSolver> shared_momentum_;
  std::array<std::vector<double>, 3> momentum_rhs_;  ///< solve_momentum's right-hand sides
  std::array<std::vector<double>, 3> u_, u_old_, u_old2_, source_, total_source_, contra_;
  std::vector<double> p_old_;  ///< pressure at the last time level but one (extrapolation)
  /// Whether the last step's outer iterations met the tolerance: only then is its pressure
  /// change extrapolated (an unconverged one is partly iteration error, which extrapolation
  /// amplified step after step in a run whose Rhie-Chow time scale was 4 dt).
  bool last_converged_ = false;
  std::array<std::vector<double>, 3> xdot_;  ///< grid velocity per point (empty: static grid)
  std::vector<double> p_, nu_;
  bool variable_viscosity_ = false;  ///< set_eddy_viscosity() was called
  std::array<std::vector<double>, 3> stress_source_;
  std::vector<double> extended_;  ///< a field and the overset rows' remote donors
  VectorFunction source_function_;
  double time_ = 0.0;
  double last_dt_ = 0.0;
  double rc_dt_ = 0.0;  ///< dt_rc of the run, set on the first step
  long step_ = 0;
  // per step state
  MomentumInputs inputs_;
  double first_residual_ = 0.0;
  StepReport report_;
  Stages stages_;
  Timers timers_;
  SparseRows rows_;
  bool has_symmetry_ = false;
};

}  // namespace carena::flow
