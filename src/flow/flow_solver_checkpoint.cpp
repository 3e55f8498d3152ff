// FlowSolver's state in a checkpoint (docs/numerics.md, "Checkpoint and restart"): the velocity
// and pressure at the last two time levels, the step's scalars, and on restore the grid placed
// and its overset connectivity assembled as the run had them at that step.
#include <cstdint>
#include <string>
#include <vector>

#include "flow/flow_solver.hpp"

namespace carena::flow {

void FlowSolver::save(io::Checkpoint& ck) const {
  const std::size_t n = geo_.layout().size();
  for (std::size_t c = 0; c < 3; ++c) {
    const std::string axis(1, static_cast<char>('x' + static_cast<int>(c)));
    ck.put("flow/u_" + axis, {n}, u_[c]);
    ck.put("flow/u_previous_" + axis, {n}, u_old_[c]);
  }
  ck.put("flow/p", {n}, p_);
  ck.put("flow/p_previous", {n}, p_old_);
  ck.put("flow/converged", {1}, std::vector<std::int64_t>{last_converged_ ? 1 : 0});
  ck.put("flow/scalars", {4}, std::vector<double>{time_, last_dt_, rc_dt_, inputs_.outflow_shift});
  ck.put("flow/step", {1}, std::vector<std::int64_t>{step_});
}

void FlowSolver::restore(const io::Checkpoint& ck) {
  const std::size_t n = geo_.layout().size();
  for (std::size_t c = 0; c < 3; ++c) {
    const std::string axis(1, static_cast<char>('x' + static_cast<int>(c)));
    u_[c] = ck.reals("flow/u_" + axis, {n});
    u_old_[c] = ck.reals("flow/u_previous_" + axis, {n});
  }
  p_ = ck.reals("flow/p", {n});
  // checkpoints before 2026-12-14 have no previous pressure: the first step then starts from p
  p_old_ = ck.contains("flow/p_previous") ? ck.reals("flow/p_previous", {n}) : p_;
  last_converged_ = ck.contains("flow/converged") && ck.integers("flow/converged", {1})[0] != 0;
  const auto& sc = ck.reals("flow/scalars", {4});
  time_ = sc[0];
  last_dt_ = sc[1];
  rc_dt_ = sc[2];
  inputs_.outflow_shift = sc[3];
  step_ = static_cast<long>(ck.integers("flow/step", {1})[0]);
  place_grid(time_);
  // the connectivity the run had at this step; the saved fields are consistent with it
  reassemble(time_, false);
}

}  // namespace carena::flow
