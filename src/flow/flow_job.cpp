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
#include "flow/force_history.hpp"
#include "flow/overset_report.hpp"
#include "flow/turbulence_model.hpp"
#include "flow/wall_distribution.hpp"
#include "grid/grid_case.hpp"
#include "grid/split.hpp"
#include "io/checkpoint.hpp"
#include "io/checkpoint_folder.hpp"
#include "io/csv_writer.hpp"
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
    // Under mpirun: the blocks over the ranks. A lone block is cut into one part per rank along
    // its longest direction that is not periodic; several blocks (flow.grid.split's pieces
    // among them) are cut further where they do not balance within 1.1 over the ranks (logged),
    // overset grids with the assembly on the uncut grid.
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
      const bool overset = has_overset_patches(grid_);
      if (!overset && grid_.blocks.size() == 1) {
        cut_lone_block_for_ranks(grid_, spec_.settings, group.size);
      } else {
        cut_for_ranks(grid_, spec_.settings, group.size, dist, overset);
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
        forces_.record(*solver_, grid_, forces_csv.get(), r);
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
    const LinearSolveCounts solves = solver_->linear_solve_counts();
    ctx.summary.set("linear_solves_unconverged", static_cast<double>(solves.unconverged), "-",
                    "momentum and pressure solves that stopped at max_iterations short of their "
                    "rtol (of this run, when resumed)");
    ctx.summary.set(
        "linear_solves_broken_down", static_cast<double>(solves.breakdowns), "-",
        "momentum and pressure solves that BiCGStab broke down in and another solve took over "
        "(PETSc's GMRES, or for the three momentum components solved together PETSc's KSP; of "
        "this run, when resumed)");
    ctx.summary.set("preconditioners_rebuilt", static_cast<double>(solves.rebuilt), "-",
                    "momentum solves that failed with the kept preconditioner (lag_preconditioner) "
                    "and were solved again with a new one (of this run, when resumed)");
    if (spec_.forces.enabled) forces_.report(ctx, *solver_, grid_);  // collective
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
    forces_.save(ck);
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
    forces_.restore(*ck);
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

  FlowCaseSpec spec_;
  parallel::Decomposition decomposition_;
  bool writer_ = true;
  ForceHistory forces_{spec_.forces};  ///< [flow.forces]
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
