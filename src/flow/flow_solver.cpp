#include "flow/flow_solver.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace carena::flow {

Eigen::Matrix3d GridMotion::rotation(double t) const {
  if (driver) return driver->pose(t).rotation;
  const double w = angular_velocity.norm();
  if (!(w > 0.0)) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(w * t, angular_velocity / w).toRotationMatrix();
}

namespace {
std::string names(const grid::Grid& grid) {
  std::string out;
  for (const auto& b : grid.blocks) out += (out.empty() ? "" : ", ") + b.name();
  return out;
}
}  // namespace

FlowSolver::FlowSolver(const grid::Block& block, std::vector<BoundaryCondition> conditions,
                       FlowSettings settings)
    : FlowSolver(grid::single_block_grid(block), std::move(conditions), std::move(settings)) {}

FlowSolver::FlowSolver(const grid::Grid& grid, std::vector<BoundaryCondition> conditions,
                       FlowSettings settings, const Distribution& distribution)
    : block_name_(names(grid)),
      geo_(grid, Layout(grid, distribution)),
      assembler_(settings.overset.assembly),
      // Far fields are classified with U_inf less the grid velocity; blocks moving relative to
      // others carry no far field (checked below), so the far fields then rest.
      bcs_(grid, geo_, std::move(conditions),
           settings.moving_blocks.empty()
               ? std::function<Eigen::Vector3d(const Eigen::Vector3d&)>(
                     [m = settings.motion](const Eigen::Vector3d& x) {
                       return m.point_velocity(x, 0.0);
                     })
               : std::function<Eigen::Vector3d(const Eigen::Vector3d&)>()),
      settings_(std::move(settings)),
      momentum_(geo_, bcs_) {
  set_motions(grid.blocks.size());
  const std::size_t n = geo_.layout().size();
  for (std::size_t c = 0; c < 3; ++c) {
    u_[c].assign(n, 0.0);
    u_old_[c].assign(n, 0.0);
    u_old2_[c].assign(n, 0.0);
    source_[c].assign(n, 0.0);
    total_source_[c].assign(n, 0.0);
    contra_[c].assign(n, 0.0);
    momentum_solvers_[c] = std::make_unique<LinearSolver>(
        std::string("momentum_") + static_cast<char>('x' + static_cast<int>(c)),
        settings_.momentum);
    momentum_solvers_[c]->set_layout(geo_.layout());
    momentum_solvers_[c]->set_extra_columns(&overset_.remote_unknowns());
  }
  p_.assign(n, 0.0);
  p_old_.assign(n, 0.0);
  nu_.assign(n, settings_.nu);
  bool any_moves = false, one_motion = true;
  for (const int k : block_motion_) {
    any_moves = any_moves || k >= 0;
    one_motion = one_motion && k == block_motion_.front();
  }
  if (any_moves)
    for (auto& v : xdot_) v.assign(n, 0.0);
  for (const auto& bc : bcs_.conditions()) {
    if (bc.kind == grid::BoundaryKind::Symmetry) has_symmetry_ = true;
  }
  // (over several ranks not with overset rows, whose remote donors are columns past the stored
  // points)
  if (!has_symmetry_ && (geo_.layout().ranks() == 1 || !has_overset_patches(grid)) &&
      SharedMatrixSolver::applies(settings_.momentum,
                                  {"momentum_x_", "momentum_y_", "momentum_z_"})) {
    shared_momentum_ = std::make_unique<SharedMatrixSolver>("momentum", settings_.momentum);
    shared_momentum_->set_layout(geo_.layout());
  }
  check_motions(any_moves && one_motion);
  if (has_symmetry_ && !settings_.motion.angular_velocity.isZero(0.0)) {
    throw Error("block '" + block_name_ +
                "': a symmetry plane cannot rotate with the grid (symmetry planes must stay "
                "normal to a coordinate axis)");
  }
  if (distribution.uncut) {
    if (distribution.origin.size() != grid.blocks.size())
      throw Error("flow: the cut grid's origins do not match its blocks");
    origin_ = distribution.origin;
  }
  // The grid the overset assembly sees: the user's blocks, before any cut for the ranks.
  const grid::Grid& uncut = distribution.uncut ? *distribution.uncut : grid;
  if (has_overset_patches(grid)) {
    // second-order upwind and the cross derivatives reach 2 points; the fourth-order scheme 3
    const int need = settings_.scheme == ConvectionScheme::FourthOrderUpwindBiased ? 3 : 2;
    if (settings_.overset.assembly.fringe_depth < need) {
      throw Error(fmt::format(
          "flow: overset fringe depth {} is below the {} layers the solver's stencils need{}",
          settings_.overset.assembly.fringe_depth, need,
          need == 3 ? " with the fourth-order convection ([flow.overset] fringe_depth = 3)" : ""));
    }
    connectivity_ = assembler_.assemble(overset_views(uncut, settings_.overset));
    // The lagged assembler starts from this state: its group connectivity is then cached from
    // the same positions (those as built) as the direct one's, also after a restart.
    // (a computed motion's positions at t + dt are known only once the step to t is done: its
    // lagged assembly is for a forecast pose, reweighted at the true one)
    for (const GridMotion& m : motions_) computed_motion_ = computed_motion_ || !m.prescribed();
    if (settings_.overset.lagged && any_moves && !one_motion)
      lagged_ = std::make_unique<overset::LaggedAssembler>(assembler_);
    overset_ = OversetRows(uncut, geo_.layout(), connectivity_, origin_);
    bcs_.set_overset(&overset_);
  }
  if (any_moves) {
    const Layout& lay = geo_.layout();
    moving_.assign(n, 0);
    motion_points_.assign(motions_.size(), std::vector<char>(n, 0));
    for (std::size_t q = 0; q < n; ++q) {
      const int k = motion_of(lay.grid_block(lay.ijk(q).block));
      if (k < 0) continue;
      moving_[q] = 1;
      motion_points_[static_cast<std::size_t>(k)][q] = 1;
    }
    // every block of the grid, not only this rank's, with the one motion
    if (!one_motion) {
      if (!overset_.any()) {
        throw Error(
            "flow: [flow.motion] blocks (or a [[flow.frame]]) moves some blocks relative to the "
            "others, which "
            "needs overset grids (blocks '" +
            block_name_ + "' have no overset patch)");
      }
      // checked on the rank that holds the block, thrown on every rank (none waits)
      std::string wrong;
      for (const BoundaryPoint& bp : bcs_.points()) {
        const auto kind = bcs_.conditions()[static_cast<std::size_t>(bp.condition)].kind;
        if (moving_[bp.node] != 0 && kind != grid::BoundaryKind::Wall && wrong.empty()) {
          wrong = "its patch '" + bcs_.conditions()[static_cast<std::size_t>(bp.condition)].patch +
                  "' is a " + grid::to_string(kind);
        }
      }
      if (geo_.layout().max(wrong.empty() ? 0.0 : 1.0) > 0.0) {
        throw Error(
            "flow: a block that moves relative to the others may carry only walls and overset "
            "boundaries" +
            (wrong.empty() ? std::string(" (a block of another rank does not)") : "; " + wrong));
      }
      built_ = uncut;
      placed_ = uncut;
      uncut_motion_.assign(uncut.blocks.size(), -1);
      for (std::size_t gb = 0; gb < grid.blocks.size(); ++gb) {
        if (moves(static_cast<int>(gb))) {
          uncut_motion_[static_cast<std::size_t>(uncut_block(static_cast<int>(gb)))] =
              motion_of(static_cast<int>(gb));
        }
      }
      for (std::size_t gb = 0; gb < grid.blocks.size(); ++gb) {
        if (motion_of(static_cast<int>(gb)) !=
            uncut_motion_[static_cast<std::size_t>(uncut_block(static_cast<int>(gb)))])
          throw Error("flow: the pieces of a block cut for the ranks must move together");
      }
      // blocks of one overset group keep their connectivity to each other: one motion
      const auto& group = settings_.overset.group;
      for (std::size_t a = 0; a < group.size() && a < uncut_motion_.size(); ++a) {
        for (std::size_t b = a + 1; b < group.size() && b < uncut_motion_.size(); ++b) {
          if (group[a] == group[b] && uncut_motion_[a] != uncut_motion_[b]) {
            throw Error(
                fmt::format("flow: blocks '{}' and '{}' are one overset group but move differently",
                            uncut.blocks[a].name(), uncut.blocks[b].name()));
          }
        }
      }
    } else {
      moving_.clear();  // the whole grid moves: one rigid motion, no re-assembly
      motion_points_.clear();
    }
  }
  if (settings_.pressure_correctors < 1 ||
      (settings_.pressure_correctors > 1 && settings_.overset.conservative)) {
    throw Error(fmt::format(
        "flow: {} pressure correctors: at least 1, and only 1 with the conservative overset "
        "coupling (its closed faces are relaxed once an outer iteration)",
        settings_.pressure_correctors));
  }
  projection_ =
      std::make_unique<Projection>(geo_, bcs_, settings_.pressure, settings_.overset.conservative);
  stages_.add("convecting velocity", [this] { update_contravariant(); });
  stages_.add("momentum", [this] { solve_momentum(); });
  stages_.add("pressure", [this] { solve_pressure(); });
}

void FlowSolver::set_initial(const VectorFunction& velocity, const ScalarFunction& pressure,
                             double t0) {
  const std::size_t n = geo_.layout().size();
  place_grid(t0);
  reassemble(t0, false);
  for (std::size_t q = 0; q < n; ++q) {
    const Eigen::Vector3d x = geo_.point(q);
    const Eigen::Vector3d v = velocity ? velocity(x, t0) : Eigen::Vector3d::Zero();
    for (std::size_t c = 0; c < 3; ++c) u_[c][q] = v[static_cast<int>(c)];
    p_[q] = pressure ? pressure(x, t0) : 0.0;
  }
  // Walls and inflows impose their velocity from the start (so that the first Courant number
  // sees a moving lid or an inflow).
  for (const BoundaryPoint& bp : bcs_.points()) {
    const BoundaryCondition& bc = bcs_.conditions()[static_cast<std::size_t>(bp.condition)];
    if (bc.kind != grid::BoundaryKind::Wall && bc.kind != grid::BoundaryKind::Inflow) continue;
    Eigen::Vector3d v =
        bc.velocity ? bc.velocity(geo_.point(bp.node), t0) : Eigen::Vector3d::Zero();
    if (bc.kind == grid::BoundaryKind::Wall && !xdot_[0].empty())
      v += Eigen::Vector3d(xdot_[0][bp.node], xdot_[1][bp.node], xdot_[2][bp.node]);
    for (std::size_t c = 0; c < 3; ++c) u_[c][bp.node] = v[static_cast<int>(c)];
  }
  // Overset: receptors take their donors' values, holes rest.
  for (auto& c : u_) overset_.interpolate(c, 0.0);
  overset_.interpolate(p_, 0.0);
  for (auto& c : u_) geo_.layout().exchange(c);
  time_ = t0;
  last_dt_ = 0.0;
  step_ = 0;
}

void FlowSolver::update_contravariant() {
  // The convecting velocity relative to the grid, U^j / J = b^j . (u - xdot) / J.
  const std::size_t n = geo_.layout().size();
  const bool moving = !xdot_[0].empty();
  for (int j = 0; j < 3; ++j) {
    auto& out = contra_[static_cast<std::size_t>(j)];
    for (std::size_t q = 0; q < n; ++q) {
      const double jac = geo_.jacobian()[q];
      if (!(jac > 0.0)) {  // a halo point that lies on no block (or the far edge of a halo)
        out[q] = 0.0;
        continue;
      }
      double s = 0.0;
      for (std::size_t c = 0; c < 3; ++c)
        s += geo_.b(j, static_cast<int>(c))[q] * (u_[c][q] - (moving ? xdot_[c][q] : 0.0));
      out[q] = s / jac;
    }
  }
}

void FlowSolver::set_eddy_viscosity(const std::vector<double>& nu_t) {
  const std::size_t n = geo_.layout().size();
  if (nu_t.size() != n) {
    throw Error(
        fmt::format("flow: the eddy viscosity has {} values for {} stored points", nu_t.size(), n));
  }
  for (std::size_t q = 0; q < n; ++q) nu_[q] = settings_.nu + nu_t[q];
  geo_.layout().exchange(nu_);
  variable_viscosity_ = true;
}

void FlowSolver::solve_pressure() {
  // One coefficient a = dt_rc / g0(BDF2) for the momentum interpolation of the face fluxes and
  // for the correction, fixed for the run: the converged spatial operator then does not depend
  // on the time step. Where a differs from dt / g0 (the first, BDF1 step; or dt below dt_rc) the
  // pressure correction acts as an under- or over-relaxed one, which the outer iterations
  // absorb (docs/numerics.md).
  const double a = rc_dt_ / 1.5;
  // PISO-type correctors: the velocity the momentum solve left, and the corrections' moves
  const int correctors = settings_.pressure_correctors;
  if (correctors > 1) {
    piso_start_ = u_;
    for (std::size_t c = 0; c < 3; ++c) piso_moved_[c].assign(u_[c].size(), 0.0);
  }
  inputs_.outflow_shift += projection_->balance_outflow(u_, p_, a);
  // The conservative coupling's closed faces: relaxed over the step's outer iterations.
  FringeRelaxation* relax = nullptr;
  if (settings_.overset.conservative) {
    if (report_.outer == 0) fringe_relax_.clear();
    fringe_relax_.factor = settings_.overset.fringe_relaxation;
    relax = &fringe_relax_;
  }
  auto div = projection_->divergence(u_, p_, a, nullptr, relax);
  // The relaxed faces' lag: their fluxes' change since the last iteration, relative to the
  // fluxes (the momentum residual does not see it).
  if (relax != nullptr && report_.outer > 0 && relax->size > 0.0) {
    report_residual(relax->change / relax->size);
  }
  double mx = 0.0;
  for (double v : div) mx = std::max(mx, std::abs(v));
  report_.continuity_residual = geo_.layout().max(mx);
  // The step's last outer iteration (the loop in step() ends after it) solves to the pressure
  // solver's rtol; the ones before it, which the next correction supersedes, may stop earlier.
  const bool last = (report_.outer > 0 && report_.momentum_residual < settings_.outer_tolerance) ||
                    report_.outer + 1 >= settings_.max_outer;
  // Every correction but a step's very last is superseded by a later one.
  const auto correct = [&](std::vector<double> d, bool intermediate) {
    if (correctors > 1) piso_before_ = u_;
    const auto r = projection_->project(u_, p_, a, inputs_.time, inputs_.bdf[0] / inputs_.dt,
                                        std::move(d), intermediate);
    if (correctors > 1) {
      for (std::size_t c = 0; c < 3; ++c) {
        for (std::size_t q = 0; q < u_[c].size(); ++q)
          piso_moved_[c][q] += u_[c][q] - piso_before_[c][q];
      }
    }
    report_.pressure_iterations += r.iterations;
  };
  report_.pressure_iterations = 0;
  correct(std::move(div), !last || correctors > 1);
  for (int k = 1; k < correctors; ++k) {
    neighbour_predictor(a);
    inputs_.outflow_shift += projection_->balance_outflow(u_, p_, a);
    correct({}, !last || k + 1 < correctors);
  }
}

void FlowSolver::check_fields(const char* where) const {
  // Collective on several ranks: every rank stops with the message of the lowest rank that
  // found a NaN/Inf, or else of the rank with the largest speed when it exceeds the limit.
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  std::size_t worst = 0;
  double top = -1.0;
  const auto describe = [&](std::size_t q, const std::string& what) {
    const auto ijk = lay.ijk(q);
    const Eigen::Vector3d x = geo_.point(q);
    return fmt::format(
        "flow diverged at step {} (t = {}), outer iteration {}, {}: {} at block '{}' point "
        "(i, j, k) = ({}, {}, {}), x = ({:.6g}, {:.6g}, {:.6g})",
        step_ + 1, inputs_.time, report_.outer + 1, where, what, lay.block_name(ijk.block), ijk[0],
        ijk[1], ijk[2], x.x(), x.y(), x.z());
  };
  std::string bad;
  for (std::size_t q = 0; q < n && bad.empty(); ++q) {
    if (!lay.real(q)) continue;
    for (std::size_t c = 0; c < 3 && bad.empty(); ++c) {
      if (!std::isfinite(u_[c][q]))
        bad = describe(q, fmt::format("velocity component {} is {}", "xyz"[c], u_[c][q]));
    }
    if (bad.empty() && !std::isfinite(p_[q]))
      bad = describe(q, fmt::format("pressure is {}", p_[q]));
    const double speed = std::sqrt(u_[0][q] * u_[0][q] + u_[1][q] * u_[1][q] + u_[2][q] * u_[2][q]);
    if (speed > top) {
      top = speed;
      worst = q;
    }
  }
  const long none = std::numeric_limits<long>::max();
  const long first_bad = lay.min(bad.empty() ? none : lay.rank());
  if (first_bad != none) {
    lay.broadcast(bad, static_cast<int>(first_bad));
    throw NumericalError(bad);
  }
  const double global_top = lay.max(top);
  if (global_top > settings_.velocity_limit) {
    const long at = lay.min(top == global_top ? lay.rank() : none);
    std::string msg;
    if (at == lay.rank()) {
      msg = describe(worst, fmt::format("the speed {:.6g} m/s exceeds flow.velocity_limit = "
                                        "{:.6g} m/s",
                                        top, settings_.velocity_limit));
    }
    lay.broadcast(msg, static_cast<int>(at));
    throw NumericalError(msg);
  }
}

double FlowSolver::max_index_speed() {
  update_contravariant();
  double top = 0.0;
  for (std::size_t q = 0; q < geo_.layout().size(); ++q) {
    if (geo_.layout().owned(q)) {  // not the halo's outer planes, whose metrics are one-sided
      top = std::max(top,
                     std::abs(contra_[0][q]) + std::abs(contra_[1][q]) + std::abs(contra_[2][q]));
    }
  }
  return geo_.layout().max(top);
}

StepReport FlowSolver::step(double dt_limit) {
  const std::size_t n = geo_.layout().size();
  const bool first = step_ == 0;
  if (first) check_fields("in the initial fields");
  const double speed = max_index_speed();
  double dt = settings_.dt;
  if (settings_.cfl > 0.0) {
    if (speed > 0.0) dt = std::min(dt, settings_.cfl / speed);
    if (!first) dt = std::min(dt, settings_.dt_growth * last_dt_);
  }
  // Land on the end without a sliver: the rest in one step when it is at most one step (to the
  // round-off that adding up the steps leaves, 1e-10 of the end time), two equal steps when it
  // is less than two (by more than that round-off). A rest equal to dt to round-off (1e-12 of
  // the end time, the end test of a run) keeps dt itself, and so does a rest equal to 2 dt to
  // round-off, so that a run stopped at t_end and resumed steps as the uninterrupted run (found
  // 2026-12-18; an older rule also split the last step in two where the sum of the steps had
  // drifted past dt; until 2026-12-24 a rest of 2 dt less round-off was split in two equal
  // steps, 0.04999999999999993 where the run to a later end took 0.05).
  const double rest = dt_limit - dt, end = time_ + dt_limit;
  const double slack = std::max(1e-9 * dt, 1e-10 * end);
  if (rest <= slack) {
    if (std::abs(rest) > 1e-12 * end) dt = dt_limit;
  } else if (rest < dt - slack) {
    dt = 0.5 * dt_limit;
  }
  if (!(dt > 0.0))
    throw Error(fmt::format("flow: time step {} at step {} is not positive", dt, step_ + 1));
  inputs_.dt = dt;
  // The largest step by default, so that dt never exceeds dt_rc (the correction is then never
  // over-relaxed).
  if (first) rc_dt_ = settings_.rhie_chow_dt > 0.0 ? settings_.rhie_chow_dt : settings_.dt;
  if (first) {
    inputs_.bdf = {1.0, -1.0, 0.0};
  } else {
    // BDF2 with variable steps, w = dt_n / dt_(n-1):
    // du/dt = [(1 + 2w)/(1 + w) u^(n+1) - (1 + w) u^n + w^2/(1 + w) u^(n-1)] / dt_n.
    const double w = dt / last_dt_;
    inputs_.bdf = {(1.0 + 2.0 * w) / (1.0 + w), -(1.0 + w), w * w / (1.0 + w)};
  }
  inputs_.time = time_ + dt;
  for (const GridMotion& m : motions_) {  // in order: a frame after the body it hangs on
    if (!m.driver) continue;
    auto timed = timers_.scope("body motion");
    m.driver->advance(inputs_.time);
  }
  place_grid(inputs_.time);
  if (!moving_.empty()) {
    auto timed = timers_.scope("overset assembly");
    // The next step foreseen with the same dt (the lagged assembly's time): not when dt
    // follows a target CFL, nor when the next step is the last or shortened to land on the
    // end (what is left after it below 2 dt).
    std::optional<double> next;
    if (settings_.cfl <= 0.0 && dt_limit - dt >= 2.0 * dt) next = inputs_.time + dt;
    reassemble(inputs_.time, true, next);
  }
  inputs_.grid_velocity = xdot_[0].empty() ? nullptr : &xdot_;
  inputs_.nu = &nu_;
  inputs_.contravariant = &contra_;
  inputs_.scheme = settings_.scheme;
  for (std::size_t c = 0; c < 3; ++c) {
    u_old2_[c] = first ? u_[c] : u_old_[c];
    u_old_[c] = u_[c];
    total_source_[c] = source_[c];
  }
  // The outer iterations start from the linear extrapolation of the last two time levels
  // (velocity and pressure); the convergence reference stays the residual of the last step's
  // fields (solve_momentum), so a better start means fewer iterations to the same level.
  if (settings_.extrapolate && !first) {
    const double w = dt / last_dt_;
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t q = 0; q < n; ++q) u_[c][q] += w * (u_old_[c][q] - u_old2_[c][q]);
    }
    for (std::size_t q = 0; q < n; ++q) {
      const double now = p_[q];
      if (last_converged_) p_[q] += w * (now - p_old_[q]);
      p_old_[q] = now;
    }
    projection_->apply_pressure_boundaries(p_, inputs_.time);
  } else {
    p_old_ = p_;
  }
  if (source_function_) {
    for (std::size_t q = 0; q < n; ++q) {
      const Eigen::Vector3d s = source_function_(geo_.point(q), inputs_.time);
      for (std::size_t c = 0; c < 3; ++c) total_source_[c][q] += s[static_cast<int>(c)];
    }
  }
  report_ = StepReport{};
  report_.step = step_ + 1;
  report_.time = inputs_.time;
  report_.dt = dt;
  report_.cfl = dt * speed;
  for (int k = 0; k < settings_.max_outer; ++k) {
    report_.outer = k;
    report_.other_residual = 0.0;
    try {
      stages_.run(timers_);
    } catch (const LinearSolveError& e) {
      // Receptors whose donor cells hold fringe points (a thin overlap) may interpolate from
      // each other in a loop; where the loop's weights multiply to one (coinciding points,
      // each the other's donor) the rows are singular and a factorization meets a zero pivot.
      // (The step is left half done, as after any error: the solver is not to be stepped on.)
      if (!e.preconditioner_failed() || connectivity_.stats.unclean == 0) throw;
      throw NumericalError(fmt::format(
          "{} at step {} (t = {:.6g}), outer iteration {}; the overset connectivity has {} "
          "receptor(s) whose donor cells hold fringe points, where the overlap is too thin: "
          "if they interpolate from each other in a loop, their rows are singular. Widen the "
          "overlap there (overset/receptors.csv, written at the start, lists them with "
          "`clean` 0)",
          e.what(), step_ + 1, inputs_.time, k + 1, connectivity_.stats.unclean));
    }
    check_fields("after the outer iteration");
    if (k > 0 && report_.momentum_residual < settings_.outer_tolerance &&
        report_.other_residual < settings_.outer_tolerance)
      break;
  }
  report_.outer += 1;
  if (overset_.any()) {
    FringeBalance fb;
    projection_->divergence(u_, p_, rc_dt_ / 1.5, &fb);
    report_.fringe_imbalance = fb.relative();
    report_.fringe_imbalance_uncorrected = fb.relative_uncorrected();
  }
  last_converged_ = report_.momentum_residual < settings_.outer_tolerance;
  time_ = inputs_.time;
  last_dt_ = dt;
  ++step_;
  return report_;
}

}  // namespace carena::flow
