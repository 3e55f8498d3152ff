#include "flow/body_coupling.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <cmath>
#include <utility>

#include "core/error.hpp"
#include "motion/kinematics.hpp"

namespace carena::flow {

BodyCoupling::BodyCoupling(BodySpec spec, motion::RigidBody body,
                           std::unique_ptr<motion::Integrator> integrator, double t0)
    : spec_(std::move(spec)), integrator_(std::move(integrator)) {
  if (!integrator_ || !integrator_->iterative()) {
    throw Error(
        "[flow.body]: the integrator must be iterative (predict and correct once per "
        "step, as \"pc3\" is)");
  }
  centre_ = body.rotation_centre();
  body.set_added_mass(motion::Mat6(spec_.added_mass.asDiagonal()));
  grid_nu_.fill(spec_.initial.nu);
  system_.add(spec_.name, std::move(body), spec_.initial);
  system_.set_time(t0);
  placed_ = pose_of(system_.state(0));
  placed_time_ = t0;
}

RigidPose BodyCoupling::pose_of(const motion::BodyState& s) const {
  RigidPose q;
  q.rotation = motion::rotation_ship_to_earth(s.eta.tail<3>());
  q.origin = centre_ + s.eta.head<3>();
  q.velocity = q.rotation * s.nu.head<3>();
  q.angular_velocity = q.rotation * s.nu.tail<3>();
  return q;
}

void BodyCoupling::advance(double t_next) {
  if (!started_) throw Error("flow: the body's start() must come before the first step");
  const double dt = t_next - system_.time();
  if (!(dt > 0.0)) {
    throw Error(fmt::format("flow: body '{}' asked to advance from t = {} to t = {}", spec_.name,
                            system_.time(), t_next));
  }
  integrator_->predict(system_, dt);
  system_.set_time(t_next);  // the integrator's t + dt, exactly the flow's
  placed_ = pose_of(system_.state(0));
  grid_nu_ = {system_.state(0).nu, grid_nu_[0], grid_nu_[1]};
  placed_time_ = t_next;
}

RigidPose BodyCoupling::pose(double t) const {
  if (std::abs(t - placed_time_) > 1e-12 * std::max(1.0, std::abs(t))) {
    throw Error(fmt::format(
        "flow: body '{}' knows its pose at t = {} only (asked for t = {}): a computed motion "
        "cannot be looked up at other times",
        spec_.name, placed_time_, t));
  }
  return placed_;
}

bool BodyCoupling::keeps_normal(const Eigen::Vector3d& n) const {
  // every axis the body may turn about (a free rotation, or an initial rate) parallel to n
  // (an initial angle tilts the axes of the others, so it counts as a turn about its own), and
  // no translation along n (the plane would leave its place)
  const auto& free = system_.body(0).free();
  for (int i = 0; i < 3; ++i) {
    const auto t = static_cast<std::size_t>(i), r = t + 3;
    if (free[r] || spec_.initial.nu[3 + i] != 0.0 || spec_.initial.eta[3 + i] != 0.0) {
      if (Eigen::Vector3d::Unit(i).cross(n).norm() > 1e-12) return false;
    }
    if ((free[t] || spec_.initial.nu[i] != 0.0) && std::abs(n[i]) > 1e-12) return false;
  }
  return true;
}

motion::Vec6 BodyCoupling::body_loads(const motion::BodyState& s) const {
  const Eigen::Matrix3d r = motion::rotation_ship_to_earth(s.eta.tail<3>());
  const Eigen::Vector3d force = fluid_.force() -
                                spec_.stiffness.head<3>().cwiseProduct(s.eta.head<3>()) +
                                spec_.external_load.head<3>();
  const Eigen::Vector3d moment = fluid_.moment() + spec_.external_load.tail<3>();
  motion::Vec6 tau;
  tau.head<3>() = r.transpose() * force;
  tau.tail<3>() = r.transpose() * moment - spec_.stiffness.tail<3>().cwiseProduct(s.eta.tail<3>());
  // the fluid's reaction to the grid's acceleration that the added mass in the body's
  // equations stands for
  return tau + spec_.added_mass.cwiseProduct(grid_acceleration_);
}

void BodyCoupling::take_fluid_loads(const FlowSolver& solver, const grid::Grid& grid) {
  WallLoadsSpec w;
  w.patches = spec_.patches;
  w.centre = placed_.origin;   // the rotation centre where the grid has it (child frames' walls
  w.centre_is_current = true;  // included)
  w.rho = spec_.rho;
  fluid_ = wall_loads(solver, grid, w);  // collective
  const Layout& lay = solver.layout();
  if (lay.ranks() > 1) {
    // Every rank integrates the body: rank 0's sums, so that no rank's state can drift from
    // another's by a reduction's round-off (the standard does not promise equal sums).
    std::array<double, 13> v{};
    const forces::Loads& l = fluid_;
    for (int c = 0; c < 3; ++c) {
      v[static_cast<std::size_t>(c)] = l.pressure_force[c];
      v[3 + static_cast<std::size_t>(c)] = l.viscous_force[c];
      v[6 + static_cast<std::size_t>(c)] = l.pressure_moment[c];
      v[9 + static_cast<std::size_t>(c)] = l.viscous_moment[c];
    }
    v[12] = l.area;
    MPI_Bcast(v.data(), 13, MPI_DOUBLE, 0, lay.comm());
    for (int c = 0; c < 3; ++c) {
      fluid_.pressure_force[c] = v[static_cast<std::size_t>(c)];
      fluid_.viscous_force[c] = v[3 + static_cast<std::size_t>(c)];
      fluid_.pressure_moment[c] = v[6 + static_cast<std::size_t>(c)];
      fluid_.viscous_moment[c] = v[9 + static_cast<std::size_t>(c)];
    }
    fluid_.area = v[12];
  }
}

void BodyCoupling::start(const FlowSolver& solver, const grid::Grid& grid) {
  take_fluid_loads(solver, grid);
  integrator_->initialize(system_, {body_loads(system_.state(0))});
  started_ = true;
}

double BodyCoupling::correct(const FlowSolver& solver, const grid::Grid& grid) {
  take_fluid_loads(solver, grid);
  const MomentumInputs& in = solver.step_inputs();
  grid_acceleration_ =
      (in.bdf[0] * grid_nu_[0] + in.bdf[1] * grid_nu_[1] + in.bdf[2] * grid_nu_[2]) / in.dt;
  // The loads of the field solved at the placed (predicted) pose, the springs at the state
  // being corrected.
  const double change = integrator_->correct(system_, {body_loads(system_.state(0))});
  const motion::BodyState& s = system_.state(0);
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(s.eta[i]) || !std::isfinite(s.nu[i])) {
      throw NumericalError(fmt::format(
          "flow: body '{}' state is not finite at t = {} (degree of freedom {}): the coupling "
          "diverged; a body lighter than the fluid it accelerates needs a stronger coupling",
          spec_.name, system_.time(), i + 1));
    }
  }
  return change;
}

void BodyCoupling::save(io::Checkpoint& ck) const {
  const motion::BodyState& s = system_.state(0);
  std::vector<double> state(s.eta.data(), s.eta.data() + 6);
  state.insert(state.end(), s.nu.data(), s.nu.data() + 6);
  ck.put("body/state", {12}, state);
  std::vector<double> pose(placed_.rotation.data(), placed_.rotation.data() + 9);
  for (const Eigen::Vector3d* v : {&placed_.origin, &placed_.velocity, &placed_.angular_velocity})
    pose.insert(pose.end(), v->data(), v->data() + 3);
  pose.push_back(placed_time_);
  ck.put("body/pose", {pose.size()}, pose);
  std::vector<double> grid_nu;
  for (const motion::Vec6& v : grid_nu_) grid_nu.insert(grid_nu.end(), v.data(), v.data() + 6);
  grid_nu.insert(grid_nu.end(), grid_acceleration_.data(), grid_acceleration_.data() + 6);
  ck.put("body/grid_nu", {4, 6}, grid_nu);
  std::vector<double> history = integrator_->history();
  ck.put("body/integrator", {history.size()}, history);
}

void BodyCoupling::restore(const io::Checkpoint& ck) {
  const auto& state = ck.reals("body/state", {12});
  motion::BodyState& s = system_.state(0);
  for (int i = 0; i < 6; ++i) {
    s.eta[i] = state[static_cast<std::size_t>(i)];
    s.nu[i] = state[static_cast<std::size_t>(i) + 6];
  }
  const auto& pose = ck.reals("body/pose", {19});
  for (int i = 0; i < 9; ++i) placed_.rotation.data()[i] = pose[static_cast<std::size_t>(i)];
  for (int i = 0; i < 3; ++i) {
    placed_.origin[i] = pose[9 + static_cast<std::size_t>(i)];
    placed_.velocity[i] = pose[12 + static_cast<std::size_t>(i)];
    placed_.angular_velocity[i] = pose[15 + static_cast<std::size_t>(i)];
  }
  placed_time_ = pose[18];
  const auto& grid_nu = ck.reals("body/grid_nu", {4, 6});
  for (std::size_t l = 0; l < 3; ++l) {
    for (int i = 0; i < 6; ++i) grid_nu_[l][i] = grid_nu[6 * l + static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < 6; ++i) grid_acceleration_[i] = grid_nu[18 + static_cast<std::size_t>(i)];
  system_.set_time(placed_time_);
  const auto& history = ck.reals("body/integrator", ck.array("body/integrator").shape);
  integrator_->set_history(history);
  started_ = true;
}

}  // namespace carena::flow
