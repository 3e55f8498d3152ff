// The overset part of FlowSolver's time step (docs/overset.md): the moving blocks placed at a
// time, the connectivity assembled again (directly, or taken from the lagged assembler that
// foresaw this time), and the fields carried onto the new fringes.
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "core/log.hpp"
#include "flow/flow_solver.hpp"
#include "overset/reweight.hpp"

namespace carena::flow {

namespace {

/// Quadratic extrapolation in time of three poses (times t[0] < t[1] < t[2]) to time `at`: the
/// origin and velocities by Lagrange's weights, the rotation in the chart of the newest, R =
/// R_2 exp(sum_i l_i log(R_2^T R_i)).
RigidPose extrapolate(const std::array<double, 3>& t, const std::array<const RigidPose*, 3>& q,
                      double at) {
  std::array<double, 3> l{};
  for (std::size_t i = 0; i < 3; ++i) {
    l[i] = 1.0;
    for (std::size_t j = 0; j < 3; ++j) {
      if (j != i) l[i] *= (at - t[j]) / (t[i] - t[j]);
    }
  }
  RigidPose out;
  out.origin.setZero();
  out.velocity.setZero();
  out.angular_velocity.setZero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 3; ++i) {
    out.origin += l[i] * q[i]->origin;
    out.velocity += l[i] * q[i]->velocity;
    out.angular_velocity += l[i] * q[i]->angular_velocity;
    if (i < 2) {
      const Eigen::AngleAxisd r(Eigen::Matrix3d(q[2]->rotation.transpose() * q[i]->rotation));
      a += l[i] * r.angle() * r.axis();
    }
  }
  const double angle = a.norm();
  out.rotation = q[2]->rotation;
  if (angle > 0.0)
    out.rotation = out.rotation * Eigen::AngleAxisd(angle, a / angle).toRotationMatrix();
  return out;
}

}  // namespace

std::optional<std::vector<RigidPose>> FlowSolver::forecast_poses(double t) const {
  if (placements_.size() < 3) return std::nullopt;
  const auto& p = placements_;
  const std::size_t n = p.size();
  const std::array<double, 3> times{p[n - 3].time, p[n - 2].time, p[n - 1].time};
  if (!(times[0] < times[1] && times[1] < times[2] && times[2] < t)) return std::nullopt;
  std::vector<RigidPose> out;
  for (std::size_t k = 0; k < motions_.size(); ++k) {
    out.push_back(
        extrapolate(times, {&p[n - 3].poses[k], &p[n - 2].poses[k], &p[n - 1].poses[k]}, t));
  }
  return out;
}

void FlowSolver::place_moving_blocks(double t, grid::Grid& to,
                                     const std::vector<RigidPose>* forecast) const {
  for (std::size_t gb = 0; gb < built_.blocks.size(); ++gb) {
    if (uncut_motion_[gb] < 0) continue;
    const auto k = static_cast<std::size_t>(uncut_motion_[gb]);
    const GridMotion& m = motions_[k];
    const grid::Block& from = built_.blocks[gb];
    grid::Block& b = to.blocks[gb];
    for (std::size_t p = 0; p < from.size(); ++p) {
      const Eigen::Vector3d x0(from.coord(0)[p], from.coord(1)[p], from.coord(2)[p]);
      const Eigen::Vector3d x =
          forecast && !m.prescribed()
              ? Eigen::Vector3d((*forecast)[k].origin + (*forecast)[k].rotation * (x0 - m.centre))
              : m.position(x0, t);
      for (int c = 0; c < 3; ++c) b.coord(c)[p] = x[c];
    }
  }
}

int FlowSolver::fringe_regions() const {
  return projection_->fringe_regions();
}

void FlowSolver::end_lagged_assembly() {
  if (lagged_ && lagged_->pending()) (void)lagged_->wait();
}

void FlowSolver::reassemble(double t, bool fill, std::optional<double> next_time) {
  if (moving_.empty()) return;
  place_moving_blocks(t, placed_);
  if (computed_motion_) {
    Placement now{t, {}};
    for (const GridMotion& m : motions_) now.poses.push_back(m.pose(t));
    // set_initial and a restart (fill off) begin the history again
    if (!fill || (!placements_.empty() && !(placements_.back().time < t))) placements_.clear();
    placements_.push_back(std::move(now));
    if (placements_.size() > 3) placements_.erase(placements_.begin());
  }
  bool foreseen = false;
  if (lagged_ && lagged_->pending()) {
    // Prescribed positions are a function of time alone, so a connectivity assembled for this
    // very time is the one a direct call would give. One assembled for forecast poses is
    // given the weights of the true ones, if they are near enough (overset::reweight).
    std::optional<Timers::Scope> waiting;
    waiting.emplace(timers_, "overset assembly: of it, waiting for the lagged one");
    overset::Connectivity c = lagged_->wait();
    waiting.reset();
    if (lagged_time_ == t && !lagged_forecast_) {
      connectivity_ = std::move(c);
      foreseen = true;
    } else if (lagged_time_ == t) {
      auto timed = timers_.scope("overset assembly: of it, reweighting the forecast");
      const overset::Reweighting w = overset::reweight(c, overset_views(ahead_, settings_.overset),
                                                       overset_views(placed_, settings_.overset));
      if (w.accepted) {
        connectivity_ = std::move(c);
        foreseen = true;
      } else {
        if (lagged_refused_++ == 0) {
          log().info(
              "overset: the lagged assembly's forecast at t = {} was refused ({}); the "
              "step assembles directly (not logged again)",
              t, w.reason);
        }
      }
    }
  }
  if (foreseen) {
    ++lagged_hits_;
  } else {
    auto timed = timers_.scope("overset assembly: of it, direct assembly");
    connectivity_ = assembler_.assemble(overset_views(placed_, settings_.overset));
    ++direct_assemblies_;
  }
  if (lagged_ && next_time) {
    std::optional<std::vector<RigidPose>> poses;
    if (computed_motion_) poses = forecast_poses(*next_time);
    if (!computed_motion_ || poses) {
      if (ahead_.blocks.empty()) ahead_ = built_;
      place_moving_blocks(*next_time, ahead_, poses ? &*poses : nullptr);
      lagged_time_ = *next_time;
      lagged_forecast_ = poses.has_value();
      lagged_->start(overset_views(ahead_, settings_.overset));  // copies the coordinates
    }
  }
  std::optional<Timers::Scope> rows_timer;
  rows_timer.emplace(timers_, "overset assembly: of it, interpolation rows");
  OversetRows next(placed_, geo_.layout(), connectivity_, origin_);
  const Layout& lay = geo_.layout();
  std::vector<std::size_t> uncovered;
  // receptors now that held no flow of their own before: holes, and orphans frozen at the
  // hole value (no active neighbour)
  std::vector<char> fresh_receptor(lay.size(), 0);
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (overset_.role(q) == OversetRole::Hole && next.role(q) != OversetRole::Hole)
      uncovered.push_back(q);
    fresh_receptor[q] = overset_.frozen(q) && next.role(q) == OversetRole::Interpolated ? 1 : 0;
  }
  overset_ = std::move(next);
  rows_timer.reset();
  if (!fill) {  // the caller sets the fields (set_initial) or has them consistent (restore)
    projection_->rebuild();
    for (auto& s : momentum_solvers_) s->reset();
    if (shared_momentum_) shared_momentum_->reset();
    for (const auto& f : after_reassembly_) f();
    return;
  }
  std::optional<Timers::Scope> fields_timer;
  fields_timer.emplace(timers_, "overset assembly: of it, fields carried");
  std::vector<std::vector<double>*> fields{&p_, &p_old_};  // the pressures first
  const std::size_t pressures = fields.size();
  for (std::size_t c = 0; c < 3; ++c) fields.insert(fields.end(), {&u_[c], &u_old_[c]});
  std::vector<double> hole_values(fields.size(), 0.0);
  for (const Carried& c : carried_) {  // other parts' fields (turbulence quantities)
    fields.push_back(c.field);
    hole_values.push_back(c.hole_value);
  }
  {
    // First a hole that became active at once (the body moved more than the fringe's depth in
    // one step): the mean of its neighbours that were not holes, from their values before this
    // assembly (a receptor's donors may be such points, so they are filled before the
    // receptors are interpolated; found 2026-12-18 by k and omega of decaying turbulence, which
    // took in holes' values through them).
    std::vector<char> fresh(lay.size(), 0);
    for (const auto q : uncovered) fresh[q] = 1;
    std::size_t owned = 0, at_once = 0;
    for (const auto q : uncovered) {
      if (!lay.owned(q)) continue;  // a copy: its owner's value comes by the exchange
      ++owned;
      if (overset_.role(q) != OversetRole::Active) continue;
      ++at_once;
      const Ijk p = lay.ijk(q);
      for (auto* f : fields) {
        double sum = 0.0;
        int count = 0;
        for (int d = 0; d < 3; ++d) {
          if (lay.flat(p.block, d)) continue;
          for (int s = -1; s <= 1; s += 2) {
            const long nb = lay.neighbour(p, d, s);
            if (nb < 0 || fresh[static_cast<std::size_t>(nb)] != 0 ||
                overset_.role(static_cast<std::size_t>(nb)) == OversetRole::Hole)
              continue;
            sum += (*f)[static_cast<std::size_t>(nb)];
            ++count;
          }
        }
        if (count > 0) (*f)[q] = sum / count;
      }
    }
    uncovered_ += std::lround(lay.sum(static_cast<double>(owned)));  // all ranks'
    uncovered_at_once_ += std::lround(lay.sum(static_cast<double>(at_once)));
  }
  for (auto* f : fields) lay.exchange(*f);  // the filled points' copies, donors too
  // Then the receptors from their donors; holes rest (the flow's fields at 0).
  // - The pressure at every receptor and time level: it has no history of its own, and the
  //   corrections only add interpolated increments, so only this keeps p = the interpolation of
  //   its donors (a receptor moving through the pressure field would drift from it otherwise).
  // - The transported fields (velocity, turbulence quantities) only at the receptors a body
  //   uncovered (holes before, with no values). The others keep their values: each is the
  //   interpolation at its own time from the donors where they were then, while the new
  //   donors stand where the grids are at t + dt, so a donor's value at t or t - dt would be
  //   the flow a grid step (U dt) away. A receptor that turns active next would take that into
  //   its BDF2 history, an error of about U du/dx / 3 in its first step, first order in h
  //   (2026-12-23: the velocity's Linf order 0.19 on the manufactured solution with a moving
  //   box, OversetMms.SpaceOrderWithTheBoxMovingThroughTheCube).
  for (std::size_t f = 0; f < fields.size(); ++f)
    overset_.interpolate(*fields[f], hole_values[f], f < pressures ? nullptr : &fresh_receptor);
  // the receptors' copies (halos, shared interface points)
  for (auto* f : fields) lay.exchange(*f);
  fields_timer.reset();
  {
    auto timed = timers_.scope("overset assembly: of it, pressure matrix and new patterns");
    projection_->rebuild();
    for (auto& s : momentum_solvers_) s->reset();
    if (shared_momentum_) shared_momentum_->reset();
  }
  auto timed = timers_.scope("overset assembly: of it, other parts (turbulence, wall distance)");
  for (const auto& f : after_reassembly_) f();
}

}  // namespace carena::flow
