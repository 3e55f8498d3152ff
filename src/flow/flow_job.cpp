// The "flow" job: an incompressible Navier-Stokes run on a box grid (lid-driven cavity,
// channels), with residual history (CSV), VTK fields, a progress line, and headline numbers in
// summary.json. Case sections: [flow], [flow.grid], [[flow.boundary]], [flow.momentum_solver],
// [flow.pressure_solver], [flow.cavity_check], [flow.forces] (wall force histories).
#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "core/case.hpp"
#include "core/error.hpp"
#include "core/job.hpp"
#include "core/log.hpp"
#include "core/process.hpp"
#include "core/progress.hpp"
#include "core/schema.hpp"
#include "core/summary.hpp"
#include "core/timers.hpp"
#include "flow/body_config.hpp"
#include "flow/body_history.hpp"
#include "flow/box_grid.hpp"
#include "flow/cavity_check.hpp"
#include "flow/flow_config.hpp"
#include "flow/flow_solver.hpp"
#include "flow/overset_report.hpp"
#include "flow/turbulence_model.hpp"
#include "flow/wall_distribution.hpp"
#include "forces/shedding.hpp"
#include "grid/grid_case.hpp"
#include "grid/split.hpp"
#include "io/checkpoint.hpp"
#include "io/checkpoint_folder.hpp"
#include "io/csv_writer.hpp"
#include "io/plot.hpp"
#include "io/vtk_writer.hpp"
#include "parallel/decompose.hpp"

namespace carena::flow {

namespace {

namespace fs = std::filesystem;

class FlowJob : public Job {
 public:
  void setup(Case& config) override {
    spec_ = read_flow_config(config);
    if (spec_.from_generator) {
      grid_ = grid::generate_grid(config);
      for (grid::Block& b : grid_.blocks) {
        if (!(spec_.box.thin && b.nk() == 2)) continue;
        // One cell thick: the k faces are periodic to each other (2D flow).
        auto& ps = b.patches();
        ps.erase(std::remove_if(ps.begin(), ps.end(),
                                [](const grid::Patch& p) {
                                  return p.face == grid::Face::KMin || p.face == grid::Face::KMax;
                                }),
                 ps.end());
        b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
        b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
      }
    } else {
      grid_.blocks.push_back(make_box(spec_.box));
    }
    if (spec_.split != std::array<int, 3>{1, 1, 1}) {
      if (grid_.blocks.size() != 1) {
        config.section("flow.grid")
            .fail("split", fmt::format("splits one block; the grid has {}", grid_.blocks.size()));
      }
      try {
        grid_ = grid::split_block(grid_.blocks[0], spec_.split);
      } catch (const Error& e) {
        config.section("flow.grid").fail("split", e.what());
      }
    }
    // Under mpirun: the blocks over the ranks (a lone block cut into one part per rank along
    // its longest direction that is not periodic, unless flow.grid.split cuts it already).
    // (Overset grids: their blocks cut where the ranks need it, the assembly on the uncut grid.)
    const ProcessGroup& group = process_group();
    Distribution dist;
    read_overset_case(config, grid_, spec_);
    body_ = read_body(config, spec_);
    if (body_) {
      spec_.settings.motion.driver = body_;
      spec_.settings.motion.centre = body_->centre();
    }
    spec_.settings.more_motions = read_frames(config, spec_, grid_, body_ != nullptr, frames_text_);
    if (group.size > 1) {
      if (has_overset_patches(grid_)) {
        cut_for_ranks(grid_, spec_.settings, group.size, dist);
      } else if (grid_.blocks.size() == 1 && spec_.split == std::array<int, 3>{1, 1, 1}) {
        cut_lone_block_for_ranks(grid_, spec_.settings, group.size);
      }
      decomposition_ = parallel::decompose(grid_, group.size);
      dist.comm = MPI_COMM_WORLD;
      dist.rank_of_block = decomposition_.rank_of_block;
    }
    solver_ = std::make_unique<FlowSolver>(grid_, spec_.boundaries, spec_.settings, dist);
    if (solver_->overset().any()) {
      for (std::size_t q = 0; q < solver_->layout().size(); ++q)
        iblank_.push_back(solver_->overset().iblank(q));
    }
    if (spec_.turbulence.model != "none") {
      try {
        turbulence_ = TurbulenceRegistry::instance().create(spec_.turbulence.model, *solver_,
                                                            spec_.turbulence);
      } catch (const InputError&) {
        throw;
      } catch (const Error& e) {
        config.section("flow.turbulence").fail("model", e.what());
      }
    }
    if (!spec_.forces.enabled && !spec_.forces.cf_stations.empty()) {
      config.section("flow.forces")
          .fail("cf_stations",
                "needs [flow.forces] enabled = true (the stations' skin friction "
                "comes from the wall distribution)");
    }
    if (spec_.forces.enabled && !spec_.forces.cf_stations.empty()) {
      const auto samples = wall_samples(*solver_, grid_, spec_.forces.loads);  // collective
      for (const double xs : spec_.forces.cf_stations) {
        if (!wall_station(samples, xs)) {
          config.section("flow.forces")
              .fail("cf_stations",
                    fmt::format("x = {} m lies on none of the chosen walls' first grid line", xs));
        }
      }
    }
  }

  void run(RunContext& ctx) override {
    writer_ = ctx.writer;
    if (solver_->layout().ranks() > 1) {
      log().info("{} blocks over {} ranks:\n{}", grid_.blocks.size(), solver_->layout().ranks(),
                 decomposition_.report(grid_));
      ctx.summary.set("ranks", static_cast<double>(solver_->layout().ranks()), "-", "MPI ranks");
      ctx.summary.set("load_imbalance", decomposition_.imbalance(), "-",
                      "points of the busiest rank over the mean");
    }
    if (solver_->overset().any()) report_connectivity(*solver_, ctx, spec_.write_connectivity);
    const InitialSpec init = spec_.initial;
    solver_->set_initial([init](const Eigen::Vector3d& x, double) { return init.at(x); }, {}, 0.0);
    const fs::path checkpoints = ctx.output / "checkpoints";
    if (ctx.resume) {
      resume(ctx, checkpoints);
    } else if (body_) {
      body_->start(*solver_, grid_);  // the initial field's loads (collective)
    }
    std::optional<BodyHistory> bodies;
    if (body_) bodies.emplace(ctx.output, writer_, ctx.resume);
    const double t_start = solver_->time();
    // Only the writer (rank 0) writes the run's files; every rank takes part in the collective
    // steps (gathering fields and loads, checkpoints of its own blocks).
    std::unique_ptr<io::CsvWriter> history;
    std::unique_ptr<io::VtkWriter> vtk;
    if (writer_) {
      history = std::make_unique<io::CsvWriter>(
          ctx.output / "residuals.csv",
          std::vector<io::CsvWriter::Column>{{"step", "-"},
                                             {"t", "s"},
                                             {"outer", "-"},
                                             {"momentum residual", "-"},
                                             {"continuity residual", "m^3/s"},
                                             {"momentum iterations", "-"},
                                             {"pressure iterations", "-"},
                                             {"max velocity change", "m/s"},
                                             {"dt", "s"},
                                             {"CFL", "-"},
                                             {"turbulence residual", "-"},
                                             {"fringe imbalance", "-"}},
          ctx.resume);
      vtk = std::make_unique<io::VtkWriter>(ctx.output, "fields", ctx.resume);
    }
    std::unique_ptr<io::CsvWriter> forces_csv;
    if (spec_.forces.enabled && writer_) {
      std::vector<io::CsvWriter::Column> cols{{"step", "-"}, {"t", "s"}};
      for (const char* part : {"pressure", "viscous"}) {
        for (const char* what : {"F", "M"}) {
          for (const char* axis : {"x", "y", "z"})
            cols.push_back({fmt::format("{}{} {}", what, axis, part), *what == 'F' ? "N" : "N m"});
        }
      }
      for (const char* c : {"Cx", "Cy", "Cz"}) cols.push_back({c, "-"});
      forces_csv = std::make_unique<io::CsvWriter>(ctx.output / "forces.csv", cols, ctx.resume);
    }
    Progress progress(t_start, spec_.t_end);
    StepStart before;
    double change = 0.0, max_cfl = 0.0, dt_min = 1e300, dt_max = 0.0, last_dt = 0.0;
    long step = 0;
    int outer_total = 0;
    for (step = 1; solver_->time() < spec_.t_end * (1.0 - 1e-12); ++step) {
      before.take(*solver_);
      const StepReport r = solver_->step(spec_.t_end - solver_->time());
      if (body_) {
        auto timed = solver_->timers().scope("body motion");
        body_->correct(*solver_, grid_);  // collective
        bodies->row(r.step, r.time, *body_);
      }
      max_cfl = std::max(max_cfl, r.cfl);
      dt_max = std::max(dt_max, r.dt);
      last_dt = r.dt;
      if (solver_->time() < spec_.t_end * (1.0 - 1e-12)) dt_min = std::min(dt_min, r.dt);
      outer_total += r.outer;
      fringe_.add(r);
      change = before.change(*solver_);  // holes and points a body uncovered left out
      if (history) {
        history->row({static_cast<double>(r.step), r.time, static_cast<double>(r.outer),
                      r.momentum_residual, r.continuity_residual,
                      static_cast<double>(r.momentum_iterations),
                      static_cast<double>(r.pressure_iterations), change, r.dt, r.cfl,
                      r.other_residual, r.fringe_imbalance});
      }
      std::vector<std::pair<std::string, double>> shown{{"mom", r.momentum_residual},
                                                        {"div", r.continuity_residual}};
      if (turbulence_) shown.emplace_back("turb", r.other_residual);
      shown.insert(shown.end(), {{"du", change}, {"CFL", r.cfl}});
      progress.update(r.step, r.time, shown);
      if (spec_.forces.enabled && r.step % spec_.forces.interval == 0)
        record_forces(forces_csv.get(), r);
      if (spec_.output_interval > 0 && r.step % spec_.output_interval == 0) write_fields(vtk.get());
      if (spec_.checkpoint_interval > 0 && r.step % spec_.checkpoint_interval == 0)
        write_checkpoint(checkpoints);
      if (spec_.steady_tolerance > 0.0 && change / r.dt < spec_.steady_tolerance) {
        log().info("steady state at step {} (du/dt = {:.3e})", r.step, change / r.dt);
        break;
      }
    }
    solver_->end_lagged_assembly();  // no thread left running (plots fork the process)
    write_fields(vtk.get());
    if (spec_.checkpoint_interval > 0) write_checkpoint(checkpoints);  // the final state
    for (const auto& [name, rec] : solver_->timers().records()) ctx.timers.add(name, rec.seconds);
    ctx.summary.set("steps", static_cast<double>(solver_->steps()), "-", "time steps taken");
    ctx.summary.set("time", solver_->time(), "s", "simulated time reached");
    const long taken = std::max(1L, step - 1);
    ctx.summary.set("mean_outer_iterations",
                    static_cast<double>(outer_total) / static_cast<double>(taken), "-",
                    "non-linear iterations per time step (of this run, when resumed)");
    ctx.summary.set("final_velocity_change", change, "m/s", "max |du| over the last step");
    ctx.summary.set("max_cfl", max_cfl, "-", "largest Courant number of a step");
    ctx.summary.set("dt_min", dt_min < 1e300 ? dt_min : last_dt, "s",
                    "smallest time step (the last, shortened one left out)");
    ctx.summary.set("dt_max", dt_max, "s", "largest time step");
    ctx.summary.set("points", static_cast<double>(solver_->layout().global_unknowns()), "-",
                    "grid points solved for (a point shared by blocks counted once)");
    ctx.summary.set("blocks", static_cast<double>(grid_.blocks.size()), "-", "blocks of the grid");
    if (spec_.forces.enabled) report_forces(ctx);
    if (bodies) bodies->report(ctx.summary, *body_);
    if (solver_->overset().any()) fringe_.report(ctx.summary, *solver_);
    if (turbulence_) turbulence_->report(ctx.summary);  // collective
    if (spec_.cavity.enabled) {
      const auto result = check_cavity(*solver_, spec_.cavity);  // collective
      if (writer_) result.report(ctx.summary, ctx.output);
    }
  }

 private:
  /// The settings the saved state depends on (a restart may change t_end and output intervals).
  std::string state_hash() const {
    const FlowSettings& f = spec_.settings;
    std::string text = "grid";
    for (const auto& b : grid_.blocks)
      text += fmt::format(" {} {} {} {}", b.name(), b.ni(), b.nj(), b.nk());
    text += fmt::format(" nu {} dt {} cfl {} scheme {} rc {}", f.nu, f.dt, f.cfl,
                        static_cast<int>(f.scheme), f.rhie_chow_dt);
    for (const BoundaryCondition& bc : spec_.boundaries)
      text += fmt::format(" {}:{}", bc.patch, grid::to_string(bc.kind));
    if (turbulence_) text += " turbulence " + turbulence_->state_text();
    // the connectivity the saved fields are consistent with
    if (solver_->overset().any()) text += overset_state_text(f, grid_);
    for (const Eigen::Vector3d* v :
         {&f.motion.velocity, &f.motion.angular_velocity, &f.motion.centre})
      text += fmt::format(" {} {} {}", v->x(), v->y(), v->z());
    if (body_) text += body_state_text(*body_);
    text += frames_text_;
    return io::checkpoint_hash(text);
  }

  void write_checkpoint(const fs::path& folder) {
    // One file per rank with several ranks (its own blocks' points).
    io::Checkpoint ck(solver_->steps(), solver_->time(), state_hash());
    const Layout& lay = solver_->layout();
    if (lay.ranks() > 1) ck.set_rank(lay.rank(), lay.ranks());
    solver_->save(ck);
    if (body_) body_->save(ck);
    if (turbulence_) turbulence_->save(ck);
    ck.put("job/force_t", {history_t_.size()}, history_t_);
    std::vector<double> f;
    for (const Eigen::Vector3d& v : history_f_) f.insert(f.end(), {v.x(), v.y(), v.z()});
    ck.put("job/force_f", {history_f_.size(), 3}, std::move(f));
    io::write_checkpoint(folder, ck, {.keep_last = spec_.checkpoint_keep});
  }

  /// Continues from the newest readable checkpoint: the solver state, the force history, and
  /// the CSV histories cut back to its step (rows written after it belong to the lost part).
  void resume(RunContext& ctx, const fs::path& folder) {
    if (!fs::is_directory(folder)) {
      throw Error(
          fmt::format("--resume: {} has no checkpoints folder ({}); the run that wrote "
                      "it needs [flow.checkpoint] interval > 0",
                      ctx.output.string(), folder.string()));
    }
    const Layout& lay = solver_->layout();
    auto ck = io::read_latest_checkpoint(folder, lay.rank(), lay.ranks());
    // Several ranks: the smallest of the ranks' newest steps, which each rank then reads (a
    // rank killed while writing has an older newest checkpoint than the others).
    const long mine = ck ? static_cast<long>(ck->step()) : -1;
    const long lowest = lay.min(mine);
    if (lowest < 0) {
      throw Error(fmt::format("--resume: no usable checkpoint in {}{}", folder.string(),
                              lay.ranks() > 1 ? " for every rank" : ""));
    }
    if (ck && ck->step() != lowest)
      ck = io::read_checkpoint(folder, lowest, lay.rank(), lay.ranks());
    ck->require_config_hash(state_hash());
    if (body_) body_->restore(*ck);  // first: the solver places the grid at the body's pose
    solver_->restore(*ck);
    if (turbulence_) turbulence_->restore(*ck);
    history_t_ = ck->reals("job/force_t", {ck->array("job/force_t").shape[0]});
    const auto& f = ck->reals("job/force_f", {history_t_.size(), 3});
    history_f_.clear();
    for (std::size_t k = 0; k < history_t_.size(); ++k)
      history_f_.emplace_back(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
    if (writer_) {
      for (const char* csv : {"residuals.csv", "forces.csv", "bodies.csv"})
        io::cut_history(ctx.output / csv, solver_->steps());
    }
    log().info("resuming at step {} (t = {}) from {}", solver_->steps(), solver_->time(),
               ck->source().string());
  }

  /// The per-point fields of the output: velocity, pressure, then the turbulence model's.
  std::vector<const std::vector<double>*> output_arrays() const {
    std::vector<const std::vector<double>*> out{&solver_->velocity()[0], &solver_->velocity()[1],
                                                &solver_->velocity()[2], &solver_->pressure()};
    if (turbulence_)
      for (const auto& f : turbulence_->output_fields()) out.push_back(f.values);
    if (!iblank_.empty()) out.push_back(&iblank_);
    return out;
  }

  /// The output fields at every point of each block as the grid has it (periodic planes
  /// repeated), in output_arrays() order, for this rank's blocks (by grid block).
  std::vector<std::vector<std::vector<double>>> block_fields() const {
    const auto& lay = solver_->layout();
    const auto arrays = output_arrays();
    std::vector<std::vector<std::vector<double>>> out(grid_.blocks.size());
    for (int bi = 0; bi < lay.blocks(); ++bi) {
      const auto gb = static_cast<std::size_t>(lay.grid_block(bi));
      const auto& block = grid_.blocks[gb];
      auto& full = out[gb];
      full.assign(arrays.size(), std::vector<double>(block.size(), 0.0));
      for (int k = 0; k < block.nk(); ++k) {
        for (int j = 0; j < block.nj(); ++j) {
          for (int i = 0; i < block.ni(); ++i) {
            const auto q = lay.stored(bi, {i, j, k});
            const auto b = block.index(i, j, k);
            for (std::size_t f = 0; f < arrays.size(); ++f) full[f][b] = (*arrays[f])[q];
          }
        }
      }
    }
    return out;
  }

  /// Every block's fields to the writer (collective: the other ranks send theirs to rank 0).
  void write_fields(io::VtkWriter* vtk) {
    const auto& lay = solver_->layout();
    for (std::size_t q = 0; q < iblank_.size(); ++q)  // a moving body's holes move with it
      iblank_[q] = solver_->overset().iblank(q);
    auto full = block_fields();
    const std::size_t count = output_arrays().size();
    if (lay.ranks() > 1) {
      for (std::size_t gb = 0; gb < grid_.blocks.size(); ++gb) {
        const int owner = decomposition_.rank_of_block[gb];
        if (owner == 0) continue;
        const auto n = static_cast<int>(grid_.blocks[gb].size());
        if (lay.rank() == 0) full[gb].resize(count);
        for (std::size_t f = 0; f < count; ++f) {
          if (lay.rank() == owner) {
            MPI_Send(full[gb][f].data(), n, MPI_DOUBLE, 0, static_cast<int>(gb), lay.comm());
          } else if (lay.rank() == 0) {
            full[gb][f].resize(static_cast<std::size_t>(n));
            MPI_Recv(full[gb][f].data(), n, MPI_DOUBLE, owner, static_cast<int>(gb), lay.comm(),
                     MPI_STATUS_IGNORE);
          }
        }
      }
    }
    if (!vtk) return;
    grid::Grid placed = grid_;  // on a moving grid, the blocks where they are now
    std::vector<std::string> extra;
    if (turbulence_)
      for (const auto& f : turbulence_->output_fields()) extra.push_back(f.name);
    // iblank (1 active, 0 hole, -1 fringe; the last output array) goes to the writer as the
    // blocks' own, which writes it with vtkGhostType: ParaView then hides the cells that touch
    // a hole.
    const bool blanked = !iblank_.empty();
    std::vector<io::VtkBlockFields> fields;
    for (std::size_t gb = 0; gb < grid_.blocks.size(); ++gb) {
      const auto& block = grid_.blocks[gb];
      if (blanked) {
        const auto& values = full[gb][count - 1];
        auto& ib = placed.blocks[gb].iblank();
        ib.resize(values.size());
        for (std::size_t b = 0; b < values.size(); ++b) ib[b] = static_cast<int>(values[b]);
      }
      if (solver_->moves(static_cast<int>(gb))) {
        grid::Block& pb = placed.blocks[gb];
        for (std::size_t b = 0; b < pb.size(); ++b) {
          const Eigen::Vector3d x = solver_->moved(
              {block.coord(0)[b], block.coord(1)[b], block.coord(2)[b]}, static_cast<int>(gb));
          for (int c = 0; c < 3; ++c) pb.coord(c)[b] = x[c];
        }
      }
      io::VtkBlockFields bf{io::VtkField::vector("velocity", full[gb][0], full[gb][1], full[gb][2]),
                            io::VtkField::scalar("pressure", full[gb][3])};
      for (std::size_t f = 0; f < extra.size(); ++f)
        bf.push_back(io::VtkField::scalar(extra[f], full[gb][4 + f]));
      fields.push_back(std::move(bf));
    }
    vtk->write(solver_->time(), placed, fields);
  }

  /// Force coefficient scale rho V^2 A / 2 (0 without a reference area).
  double force_scale() const {
    const ForcesSpec& f = spec_.forces;
    return 0.5 * f.loads.rho * f.reference_velocity * f.reference_velocity * f.reference_area;
  }

  /// Collective (the loads are summed over the ranks); `csv` is null on ranks that write no files.
  void record_forces(io::CsvWriter* csv, const StepReport& r) {
    const forces::Loads l = wall_loads(*solver_, grid_, spec_.forces.loads);
    std::vector<double> row{static_cast<double>(r.step), r.time};
    for (const Eigen::Vector3d* v :
         {&l.pressure_force, &l.pressure_moment, &l.viscous_force, &l.viscous_moment})
      row.insert(row.end(), {v->x(), v->y(), v->z()});
    const double q = force_scale();
    const Eigen::Vector3d f = l.force();
    for (int c = 0; c < 3; ++c) row.push_back(q > 0.0 ? f[c] / q : 0.0);
    if (csv) csv->row(row);
    history_t_.push_back(r.time);
    history_f_.push_back(f);
    last_loads_ = l;
  }

  void report_forces(RunContext& ctx) {
    if (history_t_.empty()) return;
    const forces::Loads& l = last_loads_;
    const char* axes[] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) {
      ctx.summary.set(fmt::format("force_{}", axes[c]), l.force()[c], "N",
                      "force of the fluid on the chosen walls, last evaluation");
      ctx.summary.set(fmt::format("moment_{}", axes[c]), l.moment()[c], "N m",
                      "moment about the centre, last evaluation");
    }
    ctx.summary.set("wetted_area", l.area, "m^2", "area of the chosen walls");
    // Time-weighted means over the averaging window (the transient left out).
    const std::size_t half = second_half();
    Eigen::Vector3d mean = history_f_.back();
    if (half + 1 < history_f_.size()) {
      mean.setZero();
      for (std::size_t n = half; n + 1 < history_f_.size(); ++n)
        mean += 0.5 * (history_t_[n + 1] - history_t_[n]) * (history_f_[n] + history_f_[n + 1]);
      mean /= history_t_.back() - history_t_[half];
    }
    const double q = force_scale();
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
    const ForcesSpec& fs = spec_.forces;
    if (q > 0.0 && fs.drag_direction.norm() > 0.0) {
      for (const auto& [name, v] : {std::pair{"last", l.force()}, std::pair{"mean", mean}}) {
        const char* when = name[0] == 'l' ? "last evaluation" : "mean over the averaging window";
        ctx.summary.set(fmt::format("{}_Cd", name), fs.drag_direction.dot(v) / q, "-",
                        fmt::format("drag coefficient (along drag_direction), {}", when));
        ctx.summary.set(fmt::format("{}_Cl", name), fs.lift_direction.dot(v) / q, "-",
                        fmt::format("lift coefficient (along lift_direction), {}", when));
      }
    }
    report_wall_distribution(ctx);
    if (q > 0.0) report_shedding(ctx, q);
    io::Panel panel;
    panel.title = "Force on the walls";
    panel.xlabel = "t [s]";
    panel.ylabel = q > 0.0 ? "force coefficient" : "force [N]";
    for (int c = 0; c < 3; ++c) {
      io::Series s;
      s.label = q > 0.0 ? fmt::format("C{}", axes[c]) : fmt::format("F{}", axes[c]);
      s.x = history_t_;
      for (const Eigen::Vector3d& f : history_f_) s.y.push_back(q > 0.0 ? f[c] / q : f[c]);
      panel.series.push_back(std::move(s));
    }
    // The averaging window alone: a start-up transient would squash the periodic part.
    const std::size_t from = second_half();
    io::Panel window = panel;
    window.title = fmt::format("Averaging window (t >= {:.4g} s)",
                               history_t_[std::min(from, history_t_.size() - 1)]);
    for (io::Series& s : window.series) {
      s.x.erase(s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(from));
      s.y.erase(s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(from));
    }
    std::vector<io::Panel> panels{panel};
    if (from > 0 && from + 1 < history_t_.size()) panels.push_back(std::move(window));
    if (writer_) io::plot_png(ctx.output / "forces.png", panels, "carena flow: wall forces");
  }

  /// The pressure and skin-friction coefficients along the walls (wall_distribution.csv, a
  /// plot), and the skin friction at the chosen stations. Collective.
  void report_wall_distribution(RunContext& ctx) {
    const auto samples = wall_samples(*solver_, grid_, spec_.forces.loads);
    if (!writer_ || samples.empty()) return;
    const ForcesSpec& f = spec_.forces;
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

  /// First sample of the averaging window: from [flow.forces] average_from, or the second half
  /// of the simulated time spanned by the force history.
  std::size_t second_half() const {
    const double mid = spec_.forces.average_from > 0.0
                           ? spec_.forces.average_from
                           : 0.5 * (history_t_.front() + history_t_.back());
    return static_cast<std::size_t>(std::lower_bound(history_t_.begin(), history_t_.end(), mid) -
                                    history_t_.begin());
  }

  /// Periodic shedding over the averaging window (the transient left out).
  void report_shedding(RunContext& ctx, double q) {
    const std::size_t half = second_half();
    std::vector<double> t, cd, cl;
    for (std::size_t n = half; n < history_f_.size(); ++n) {
      t.push_back(history_t_[n]);
      cd.push_back(history_f_[n].x() / q);
      cl.push_back(history_f_[n].y() / q);
    }
    const ForcesSpec& f = spec_.forces;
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

  FlowCaseSpec spec_;
  parallel::Decomposition decomposition_;
  bool writer_ = true;
  std::vector<double> history_t_;
  std::vector<Eigen::Vector3d> history_f_;
  forces::Loads last_loads_;
  grid::Grid grid_;
  std::unique_ptr<FlowSolver> solver_;
  std::shared_ptr<BodyCoupling> body_;  ///< [flow.body]: the blocks moved by the loads
  std::string frames_text_;             ///< [[flow.frame]]s, for the checkpoints' hash
  std::vector<double> iblank_;          ///< overset: per stored point, for the VTK output
  FringeHistory fringe_;
  std::unique_ptr<TurbulenceModel> turbulence_;  ///< its stage refers to the solver: after it
};

const bool registered =
    JobRegistry::instance().add("flow", "incompressible Navier-Stokes (cavity, channel, cylinder)",
                                [] { return std::make_unique<FlowJob>(); });

}  // namespace
}  // namespace carena::flow
