// Cost of the flow solver per grid point and time step against grid size (issue 3: from about
// 16k to 1M points the pressure-solver iterations stay bounded and the cost grows no faster
// than N^1.1). Case: a lid-driven cubic cavity at Re 400 (walls only, the pinned pressure
// correction), n^3 points, dt = 0.5 h (a Courant number of about 0.5 under the lid), started
// from rest with two untimed steps, then three timed ones (steps with their outer iterations);
// one sample runs cavities(n) such cavities, as many as give every grid's sample the same timed
// work (point-steps).
// The linear solvers' settings are those cases/cavity_re100.toml runs with: rtol 1e-6 for the
// momentum and the pressure, the pressure's intermediate solves at the case file's default
// rtol_intermediate 1e-3 (since 2026-12-25; before, every pressure solve went to 1e-6). The three
// momentum components are solved together (SharedMatrixSolver, FlowSettings' default since the
// evening of 2026-12-25); PETSC_OPTIONS with any -momentum_x_ option selects PETSc's three KSP
// solves instead, for comparison.
// Counters: points, cavities per sample, outer iterations per step, pressure and momentum Krylov
// iterations per outer iteration, processor microseconds per point and step (the figure to compare
// across sizes), and each stage's wall-clock microseconds per point and step (us_<stage>).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <string>

#include "core/log.hpp"
#include "flow/boundary.hpp"
#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "flow/geometry.hpp"
#include "flow/layout.hpp"
#include "flow/linear_solver.hpp"
#include "flow/momentum.hpp"
#include "flow/petsc_session.hpp"
#include "flow/sparse_rows.hpp"

namespace {

using namespace carena::flow;

/// The unit cube on n^3 points.
carena::grid::Block cube(int n) {
  BoxSpec box;
  box.points = {n, n, n};
  box.upper = {1.0, 1.0, 1.0};
  box.thin = false;
  return make_box(box);
}

/// Walls at rest, and the lid (jmax) moving at 1 in x.
std::vector<BoundaryCondition> cavity_walls() {
  std::vector<BoundaryCondition> walls;
  for (const char* face : {"imin", "imax", "jmin", "kmin", "kmax"}) {
    BoundaryCondition w;
    w.patch = face;
    walls.push_back(w);
  }
  BoundaryCondition lid;
  lid.patch = "jmax";
  lid.velocity = [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(1.0, 0.0, 0.0); };
  walls.push_back(lid);
  return walls;
}

/// The grids of every benchmark here: 25^3 = 15.6k, 40^3 = 64k, 64^3 = 262k, 100^3 = 1M points.
void grid_sizes(benchmark::internal::Benchmark* b) {
  for (const int n : {25, 40, 64, 100}) b->Arg(n);
}

/// The cavities one sample of cavity_step runs on n^3 points: as many as make its timed work
/// (3 steps each) that of one 1M-point cavity (64 at 15.6k points, 16 at 64k, 4 at 262k), so
/// that on a shared machine every grid's sample averages over the other load alike. (Until
/// 2026-12-25 a sample was one cavity: 0.1 s of processor time at 15.6k points against 13 s at
/// 1M, and the fastest of such short samples could fall wholly in a quiet moment.)
int cavities(int n) {
  return std::max(1, static_cast<int>(std::lround(std::pow(100.0 / n, 3))));
}

void cavity_step(benchmark::State& state) {
  carena::set_log_level("warn");
  const int n = static_cast<int>(state.range(0));
  FlowSettings s;
  s.nu = 1.0 / 400.0;
  s.dt = 0.5 / (n - 1);
  s.max_outer = 10;
  s.momentum.rtol = 1e-6;
  s.pressure.rtol = 1e-6;
  s.pressure.rtol_intermediate = 1e-3;
  const carena::grid::Block block = cube(n);
  double outer = 0.0, pressure = 0.0, momentum = 0.0, seconds = 0.0, points = 0.0;
  long steps = 0;
  std::map<std::string, double> stages;
  for ([[maybe_unused]] auto _ : state) {
    for (int cavity = 0; cavity < cavities(n); ++cavity) {
      // the set-up and the first two steps (from rest) untimed, each cavity alike
      FlowSolver solver(block, cavity_walls(), s);
      solver.set_initial({}, {}, 0.0);
      for (int k = 0; k < 2; ++k) solver.step();
      const std::map<std::string, carena::Timers::Record> untimed = solver.timers().records();
      for (int k = 0; k < 3; ++k) {
        // processor time: on a shared machine the wall clock also counts waiting for a core
        const std::clock_t start = std::clock();
        const StepReport r = solver.step();
        seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
        outer += r.outer;
        pressure += r.pressure_iterations;  // of the last outer iteration
        momentum += r.momentum_iterations;
        ++steps;
      }
      for (const auto& [name, record] : solver.timers().records()) {
        const auto before = untimed.find(name);
        stages[name] += record.seconds - (before == untimed.end() ? 0.0 : before->second.seconds);
      }
      points = static_cast<double>(solver.layout().size());
    }
  }
  const auto per_step = [&](double v) { return v / static_cast<double>(steps); };
  state.counters["points"] = points;
  state.counters["cavities"] = cavities(n);
  state.counters["outer_per_step"] = per_step(outer);
  state.counters["pressure_iterations"] = per_step(pressure);
  state.counters["momentum_iterations"] = per_step(momentum);
  state.counters["us_per_point_step"] = 1e6 * per_step(seconds) / points;
  // Each stage's share, from its wall-clock timer (the timed steps only), in the same unit;
  // wall clock, so on a shared machine they need not add up to the processor-time total.
  for (const auto& [name, spent] : stages) {
    state.counters["us_" + name] = 1e6 * per_step(spent) / points;
  }
}

// grid_sizes(); one sample is cavities(n) cavities of 3 timed steps each (the largest takes
// seconds a step on one core).
BENCHMARK(cavity_step)
    ->Apply(grid_sizes)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The momentum equations' assembly alone, as each outer iteration of cavity_step does it: the
// rows of the first component (its matrix, shared by the other two) and the right-hand sides of
// all three, on the same cavity, with the convecting fluxes of a smooth rotating field. No
// solve: the figure isolates carena's own loops from PETSc's and hypre's kernels.
void momentum_assembly(benchmark::State& state) {
  carena::set_log_level("warn");
  const int n = static_cast<int>(state.range(0));
  const carena::grid::Block block = cube(n);
  const Geometry geo(block, Layout(carena::grid::single_block_grid(block)));
  const BoundaryMap bcs(block, geo, cavity_walls());
  const MomentumAssembler assembler(geo, bcs);
  const std::size_t size = geo.layout().size();
  std::array<std::vector<double>, 3> contravariant, previous;
  std::vector<double> nu(size, 1.0 / 400.0), p(size, 0.0);
  for (std::size_t q = 0; q < size; ++q) {
    const Eigen::Vector3d x = geo.point(q);
    const double ux = std::sin(3.0 * x.y()), uy = -std::sin(3.0 * x.x()), uz = 0.1 * x.z();
    for (int j = 0; j < 3; ++j) {
      contravariant[static_cast<std::size_t>(j)].push_back(
          (geo.b(j, 0)[q] * ux + geo.b(j, 1)[q] * uy + geo.b(j, 2)[q] * uz) / geo.jacobian()[q]);
    }
    p[q] = std::cos(x.x()) * std::cos(x.y());
  }
  for (auto& v : previous) v.assign(size, 0.1);
  MomentumInputs in;
  in.dt = 0.5 / (n - 1);
  in.bdf = {1.5, -2.0, 0.5};
  in.nu = &nu;
  in.contravariant = &contravariant;
  SparseRows rows;
  std::vector<double> rhs;
  const auto assemble_all = [&] {
    for (int c = 0; c < 3; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      const ComponentState s{&previous[uc], &previous[uc], &p, nullptr};
      assembler.assemble(in, c, s, c == 0 ? &rows : nullptr, rhs);
    }
  };
  assemble_all();  // the vectors' first allocation
  double seconds = 0.0;
  long assemblies = 0;
  for ([[maybe_unused]] auto _ : state) {
    const std::clock_t start = std::clock();
    assemble_all();
    seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    ++assemblies;
    benchmark::DoNotOptimize(rows.values().data());
    benchmark::DoNotOptimize(rhs.data());
  }
  const auto points = static_cast<double>(size);
  state.counters["points"] = points;
  state.counters["entries_per_row"] = static_cast<double>(rows.cols().size()) / points;
  state.counters["us_per_point_assembly"] =
      1e6 * seconds / (points * static_cast<double>(assemblies));
}

BENCHMARK(momentum_assembly)->Apply(grid_sizes)->Iterations(5)->Unit(benchmark::kMillisecond);

// References for the growth of the cost per point with N that owes nothing to the flow solver's
// algorithm: on the same n^3 points, the 7-point Laplacian (identity rows on the boundary)
// multiplied by a vector (carena's SparseRows, a memory-bound stream), and solved by GMRES with
// BoomerAMG at hypre's defaults (the pressure solver's settings in cavity_step) to 1e-6 from
// zero, the AMG set-up excluded. A bounded iteration count and a cost per point and
// iteration that grows as the flow step's does would put the growth in the machine's memory
// hierarchy rather than in carena's own loops.
carena::flow::SparseRows laplacian(int n) {
  const auto at = [n](int i, int j, int k) {
    return static_cast<long>(i) + static_cast<long>(n) * (j + static_cast<long>(n) * k);
  };
  carena::flow::SparseRows a(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        a.begin_row(static_cast<std::size_t>(at(i, j, k)));
        if (i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1) {
          a.add(at(i, j, k), 1.0);
          continue;
        }
        a.add(at(i, j, k), 6.0);
        for (const long m : {at(i - 1, j, k), at(i + 1, j, k), at(i, j - 1, k), at(i, j + 1, k),
                             at(i, j, k - 1), at(i, j, k + 1)}) {
          a.add(m, -1.0);
        }
      }
    }
  }
  a.finish();
  return a;
}

void reference_matvec(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const carena::flow::SparseRows a = laplacian(n);
  std::vector<double> x(a.rows(), 1.0), y;
  for (std::size_t q = 0; q < x.size(); ++q) x[q] = 1.0 + 1e-3 * static_cast<double>(q % 97);
  double seconds = 0.0;
  long products = 0;
  for ([[maybe_unused]] auto _ : state) {
    const std::clock_t start = std::clock();
    for (int r = 0; r < 20; ++r) a.multiply(x, y);
    seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    products += 20;
    benchmark::DoNotOptimize(y.data());
  }
  const auto points = static_cast<double>(a.rows());
  state.counters["points"] = points;
  state.counters["us_per_point_product"] = 1e6 * seconds / (points * static_cast<double>(products));
}

void reference_amg_solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  carena::flow::PetscSession::ensure();
  const carena::flow::SparseRows a = laplacian(n);
  carena::flow::LinearSolverSettings settings;
  settings.ksp = "gmres";
  settings.pc = "hypre";
  settings.rtol = 1e-6;
  carena::flow::LinearSolver solver("reference", settings);
  solver.set_matrix(a);
  std::vector<double> b(a.rows()), x(a.rows(), 0.0);
  for (std::size_t q = 0; q < b.size(); ++q) b[q] = std::sin(0.37 * static_cast<double>(q));
  (void)solver.solve(b, x);  // the set-up
  double seconds = 0.0, iterations = 0.0;
  for ([[maybe_unused]] auto _ : state) {
    std::fill(x.begin(), x.end(), 0.0);
    const std::clock_t start = std::clock();
    const auto r = solver.solve(b, x);
    seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    iterations += r.iterations;
  }
  const auto points = static_cast<double>(a.rows());
  state.counters["points"] = points;
  state.counters["iterations"] = iterations / static_cast<double>(state.iterations());
  state.counters["us_per_point_iteration"] = 1e6 * seconds / (points * iterations);
}

BENCHMARK(reference_matvec)->Apply(grid_sizes)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(reference_amg_solve)->Apply(grid_sizes)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
