#include "flow/force_history.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/log.hpp"
#include "core/summary.hpp"
#include "flow/flow_solver.hpp"
#include "flow/wall_distribution.hpp"
#include "flow/wall_loads.hpp"
#include "forces/shedding.hpp"
#include "grid/block.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/plot.hpp"

namespace carena::flow {

void ForceHistory::save(io::Checkpoint& checkpoint) const {
  checkpoint.put("job/force_t", {t_.size()}, t_);
  std::vector<double> f;
  for (const Eigen::Vector3d& v : f_) f.insert(f.end(), {v.x(), v.y(), v.z()});
  checkpoint.put("job/force_f", {f_.size(), 3}, std::move(f));
}

void ForceHistory::restore(const io::Checkpoint& checkpoint) {
  t_ = checkpoint.reals("job/force_t", {checkpoint.array("job/force_t").shape[0]});
  const auto& f = checkpoint.reals("job/force_f", {t_.size(), 3});
  f_.clear();
  for (std::size_t k = 0; k < t_.size(); ++k) f_.emplace_back(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
}

double ForceHistory::scale() const {
  const ForcesSpec& f = *spec_;
  return 0.5 * f.loads.rho * f.reference_velocity * f.reference_velocity * f.reference_area;
}

void ForceHistory::record(const FlowSolver& solver, const grid::Grid& grid, io::CsvWriter* csv,
                          const StepReport& r) {
  const forces::Loads l = wall_loads(solver, grid, spec_->loads);
  std::vector<double> row{static_cast<double>(r.step), r.time};
  for (const Eigen::Vector3d* v :
       {&l.pressure_force, &l.pressure_moment, &l.viscous_force, &l.viscous_moment})
    row.insert(row.end(), {v->x(), v->y(), v->z()});
  const double q = scale();
  const Eigen::Vector3d f = l.force();
  for (int c = 0; c < 3; ++c) row.push_back(q > 0.0 ? f[c] / q : 0.0);
  if (csv) csv->row(row);
  t_.push_back(r.time);
  f_.push_back(f);
  last_ = l;
}

void ForceHistory::report(RunContext& ctx, const FlowSolver& solver, const grid::Grid& grid) const {
  if (t_.empty()) return;
  const forces::Loads& l = last_;
  const char* axes[] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) {
    ctx.summary.set(fmt::format("force_{}", axes[c]), l.force()[c], "N",
                    "force of the fluid on the chosen walls, last evaluation");
    ctx.summary.set(fmt::format("moment_{}", axes[c]), l.moment()[c], "N m",
                    "moment about the centre, last evaluation");
  }
  ctx.summary.set("wetted_area", l.area, "m^2", "area of the chosen walls");
  // Time-weighted means over the averaging window (the transient left out).
  const std::size_t half = window_start();
  Eigen::Vector3d mean = f_.back();
  if (half + 1 < f_.size()) {
    mean.setZero();
    for (std::size_t n = half; n + 1 < f_.size(); ++n)
      mean += 0.5 * (t_[n + 1] - t_[n]) * (f_[n] + f_[n + 1]);
    mean /= t_.back() - t_[half];
  }
  const double q = scale();
  if (q > 0.0) {
    for (int c = 0; c < 3; ++c) {
      ctx.summary.set(fmt::format("mean_C{}", axes[c]), mean[c] / q, "-",
                      "force coefficient, time mean over the averaging window");
    }
  }
  if (q > 0.0) {
    for (int c = 0; c < 3; ++c) {
      ctx.summary.set(fmt::format("last_C{}", axes[c]), l.force()[c] / q, "-",
                      "force coefficient, last evaluation (a steady run's result)");
    }
  }
  const ForcesSpec& fs = *spec_;
  if (q > 0.0 && fs.drag_direction.norm() > 0.0) {
    for (const auto& [name, v] : {std::pair{"last", l.force()}, std::pair{"mean", mean}}) {
      const char* when = name[0] == 'l' ? "last evaluation" : "mean over the averaging window";
      ctx.summary.set(fmt::format("{}_Cd", name), fs.drag_direction.dot(v) / q, "-",
                      fmt::format("drag coefficient (along drag_direction), {}", when));
      ctx.summary.set(fmt::format("{}_Cl", name), fs.lift_direction.dot(v) / q, "-",
                      fmt::format("lift coefficient (along lift_direction), {}", when));
    }
  }
  report_wall_distribution(ctx, solver, grid);
  if (q > 0.0) report_shedding(ctx, q);
  io::Panel panel;
  panel.title = "Force on the walls";
  panel.xlabel = "t [s]";
  panel.ylabel = q > 0.0 ? "force coefficient" : "force [N]";
  for (int c = 0; c < 3; ++c) {
    io::Series s;
    s.label = q > 0.0 ? fmt::format("C{}", axes[c]) : fmt::format("F{}", axes[c]);
    s.x = t_;
    for (const Eigen::Vector3d& f : f_) s.y.push_back(q > 0.0 ? f[c] / q : f[c]);
    panel.series.push_back(std::move(s));
  }
  // The averaging window alone: a start-up transient would squash the periodic part.
  const std::size_t from = window_start();
  io::Panel window = panel;
  window.title = fmt::format("Averaging window (t >= {:.4g} s)", t_[std::min(from, t_.size() - 1)]);
  for (io::Series& s : window.series) {
    s.x.erase(s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(from));
    s.y.erase(s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(from));
  }
  std::vector<io::Panel> panels{panel};
  if (from > 0 && from + 1 < t_.size()) panels.push_back(std::move(window));
  if (ctx.writer) io::plot_png(ctx.output / "forces.png", panels, "carena flow: wall forces");
}

void ForceHistory::report_wall_distribution(RunContext& ctx, const FlowSolver& solver,
                                            const grid::Grid& grid) const {
  const auto samples = wall_samples(solver, grid, spec_->loads);
  if (!ctx.writer || samples.empty()) return;
  const ForcesSpec& f = *spec_;
  const double q = 0.5 * f.loads.rho * f.reference_velocity * f.reference_velocity;
  write_wall_distribution(ctx.output, samples, q);
  for (const double xs : f.cf_stations) {
    const auto at = wall_station(samples, xs);  // setup() checked the grid as built
    if (!at) {                                  // a moving grid has carried the wall away from it
      log().warn(
          "forces: x = {} m lies on none of the chosen walls' first grid line now; its "
          "skin friction is not reported",
          xs);
      continue;
    }
    const WallSample &sa = samples[at->first], &sb = samples[at->first + 1];
    const double w = at->second;
    ctx.summary.set(fmt::format("cf_at_x_{}", xs),
                    (1.0 - w) * skin_friction(sa, q) + w * skin_friction(sb, q), "-",
                    fmt::format("skin friction at x = {} m (patch '{}')", xs, sa.patch));
  }
}

std::size_t ForceHistory::window_start() const {
  const double mid =
      spec_->average_from > 0.0 ? spec_->average_from : 0.5 * (t_.front() + t_.back());
  return static_cast<std::size_t>(std::lower_bound(t_.begin(), t_.end(), mid) - t_.begin());
}

void ForceHistory::report_shedding(RunContext& ctx, double q) const {
  const std::size_t half = window_start();
  std::vector<double> t, cd, cl;
  for (std::size_t n = half; n < f_.size(); ++n) {
    t.push_back(t_[n]);
    cd.push_back(f_[n].x() / q);
    cl.push_back(f_[n].y() / q);
  }
  const ForcesSpec& f = *spec_;
  const auto s = forces::analyse_shedding(t, cd, cl, f.reference_length, f.reference_velocity);
  if (!s) {
    return log().info(
        "forces: no periodic side force in the averaging window (3 upward "
        "crossings of its mean are needed for a Strouhal number)");
  }
  // round-off crossings of a steady side force (an airfoil at 0 degrees) are no shedding
  const double scale = std::max(std::abs(s->mean_drag), std::abs(cl.back()));
  if (s->lift_amplitude < 1e-4 * scale) {
    return log().info("forces: steady side force (amplitude {:.1e} of {:.3g})", s->lift_amplitude,
                      scale);
  }
  // noise about a steady side force crosses its mean at irregular intervals a few samples
  // apart; shedding repeats over many
  if (!s->regular()) {
    return log().info(
        "forces: the side force crosses its mean at irregular or unresolved intervals ({} "
        "cycles of {:.3g} to {:.3g} s, the shortest over {} samples; amplitude {:.1e}): no "
        "periodic shedding, no Strouhal number",
        s->cycles, s->shortest_period, s->longest_period, s->fewest_samples, s->lift_amplitude);
  }
  ctx.summary.set("strouhal", s->strouhal, "-", "f L / V from the side-force period");
  ctx.summary.set("shedding_period", s->period, "s", "period of the side force");
  ctx.summary.set("mean_drag_coefficient", s->mean_drag, "-", "mean Cx over whole cycles");
  ctx.summary.set("lift_amplitude", s->lift_amplitude, "-", "half the peak-to-peak Cy");
  ctx.summary.set("shedding_cycles", s->cycles, "-", "whole cycles the figures are taken over");
  log().info("forces: St = {:.4f}, mean Cx = {:.4f}, Cy amplitude = {:.4f} over {} cycles",
             s->strouhal, s->mean_drag, s->lift_amplitude, s->cycles);
}

}  // namespace carena::flow
