// SharedMatrixSolver's state and kernels (its .cpp files only): the matrix split into the
// block of this rank's unknowns and the columns of other ranks' points, the ILU(0) factors, the
// interleaved work vectors, and the lockstep BiCGStab.
#pragma once

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flow/shared_matrix_solver.hpp"

namespace carena::flow {

namespace shared_matrix {

inline constexpr auto L = static_cast<std::size_t>(SharedMatrixSolver::lanes);
/// PETSc's zero-pivot test of a factorization without a shift: |pivot| <= zero_pivot, PCFactor's
/// default of 100 machine epsilons.
inline constexpr double zero_pivot = 2.220446049250313e-14;
/// PETSc's default divergence tolerance (relative, as LinearSolver's test takes it).
inline constexpr double divergence = 1e5;

/// Where a component's recurrence stands. Exhausted: at its iteration limit short of the
/// tolerance; Diverged: its residual grew 1e5 times over or turned non-finite with kept factors
/// (the solve is redone with factors of its own matrix, as LinearSolver redoes any failed solve
/// with a kept preconditioner; with its own factors that throws).
enum class Lane { Active, Converged, Exhausted, Diverged, Broken };

}  // namespace shared_matrix

using shared_matrix::L;
using shared_matrix::Lane;

struct SharedMatrixSolver::Impl {
  std::size_t n = 0;  ///< this rank's unknowns
  const Layout* layout = nullptr;
  // The matrix's rows of this rank's unknowns, in their numbering, each row's columns ascending:
  // the columns of this rank's unknowns (PETSc's diagonal block, the one block Jacobi factors;
  // entries that meet in one place summed, columns of points with no unknown dropped) and apart
  // from them the columns of other ranks' points, by the stored point that copies each (its
  // value comes with Layout::exchange_unknowns before each product).
  std::vector<int> ptr, col, diag;
  std::vector<double> val;
  std::vector<int> gptr, gcol;
  std::vector<double> gval;
  mutable std::vector<double> halo;  ///< the other ranks' values, by stored point (product())
  /// SparseRows entry -> its place: k >= 0 in val, -2 - k in gval, -1 dropped
  std::vector<int> place;
  bool one_to_one = false;                     ///< each place in val and gval is one entry's
  std::vector<int> pattern_ptr, pattern_cols;  ///< the SparseRows pattern it was built from
  // ILU(0) on the matrix's pattern: L (unit diagonal) and U (off the diagonal) apart, so that
  // each sweep reads only its own factor; the inverse pivots.
  std::vector<int> lptr, uptr;
  std::vector<double> lval, uval, inv_pivot, work;
  // Each row's columns by its shape: the offsets col - i of its entries (ascending, the
  // diagonal at `diag`), shared by every row with the same ones (on a structured block all but
  // the rows near its faces share one). The products and sweeps read a shape number a row, not
  // a column an entry: on the 3D cavity's 13 entries a row, 4 bytes against 52 for each pass over
  // the matrix, and about a fifth of what a pass over the matrix and its vectors moves.
  struct Shape {
    int begin = 0, size = 0, diag = 0;  ///< its offsets, their number, the diagonal's place
  };
  std::vector<Shape> shapes;
  std::vector<int> offsets;
  std::vector<std::uint32_t> shape_of;  ///< per row
  std::vector<int> marker;
  bool factored = false;  ///< factors exist (for this matrix unless kept)
  bool kept = false;      ///< the factors are those of an earlier matrix
  int fresh = 0;          ///< most iterations a solve took with factors of its own matrix
  const SparseRows* last = nullptr;
  // interleaved vectors (unknown i, lane c at L i + c)
  std::vector<double> b, x, x0, r, rhat, p, phat, v, s, shat, t;
  std::unique_ptr<LinearSolver> fallback;  ///< PETSc, for a component that broke down

  struct State {
    Lane lane = Lane::Converged;
    int its = 0;
    double bnorm = 0.0, start = 0.0, norm = 0.0, ttol = 0.0;
    double rho = 1.0, rho_old = 1.0, alpha = 1.0, omega = 1.0;
  };

  /// out = M^-1 in, with in = a + f (c - g e) formed on the fly and stored in `in` (the
  /// BiCGStab direction p = r + beta (p - omega v) with a = r, c = p, e = v, or s = r - alpha v
  /// with c = nullptr): the forward sweep's reads are the combination's.
  template <std::size_t K>
  void precondition(const double* a, double* c, const double* e, const std::array<double, K>& f,
                    const std::array<double, K>& g, double* store, double* out) const {
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, K> y{};
      for (std::size_t uk = 0; uk < K; ++uk) {
        const std::size_t q = K * i + uk;
        const double w = c ? a[q] + f[uk] * (c[q] - g[uk] * e[q]) : a[q] - f[uk] * e[q];
        store[q] = w;
        y[uk] = w;
      }
      const Shape& shape = shapes[shape_of[i]];
      const int* off = offsets.data() + shape.begin;
      const double* lv = lval.data() + lptr[i];
      const double* oi = out + K * i;
      for (int j = 0; j < shape.diag; ++j) {
        const double l = lv[j];
        const double* yj = oi + static_cast<long>(K) * off[j];
        for (std::size_t k = 0; k < K; ++k) y[k] -= l * yj[k];
      }
      for (std::size_t k = 0; k < K; ++k) out[K * i + k] = y[k];
    }
    for (std::size_t i = n; i-- > 0;) {
      std::array<double, K> y{};
      for (std::size_t k = 0; k < K; ++k) y[k] = out[K * i + k];
      const Shape& shape = shapes[shape_of[i]];
      const int* off = offsets.data() + shape.begin;
      const double* uv = uval.data() + uptr[i];  // (U's first entry: the diagonal's next)
      const double* oi = out + K * i;
      for (int j = shape.diag + 1; j < shape.size; ++j) {
        const double u = uv[j - shape.diag - 1];
        const double* xj = oi + static_cast<long>(K) * off[j];
        for (std::size_t k = 0; k < K; ++k) y[k] -= u * xj[k];
      }
      for (std::size_t k = 0; k < K; ++k) out[K * i + k] = y[k] * inv_pivot[i];
    }
  }

  /// y = A x; d1 += y . w1, d2 += y . y, d3 += w1 . w1 per lane (those asked for).
  template <std::size_t K>
  void product(const double* xv, double* y, const double* w1, std::array<double, K>* d1,
               std::array<double, K>* d2, std::array<double, K>* d3) const {
    // over several ranks always (the exchange pairs each rank with its peers, whether or not
    // its own rows read their values)
    const bool ghosts = !halo.empty();
    if (ghosts) layout->exchange_unknowns(xv, K, halo);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, K> sum{};
      const Shape& shape = shapes[shape_of[i]];
      const int* off = offsets.data() + shape.begin;
      const double* av = val.data() + ptr[i];
      const double* xi = xv + K * i;
      for (int e = 0; e < shape.size; ++e) {
        const double a = av[e];
        const double* xj = xi + static_cast<long>(K) * off[e];
        for (std::size_t k = 0; k < K; ++k) sum[k] += a * xj[k];
      }
      if (ghosts) {
        for (int e = gptr[i]; e < gptr[i + 1]; ++e) {
          const double a = gval[static_cast<std::size_t>(e)];
          const double* xj =
              halo.data() + K * static_cast<std::size_t>(gcol[static_cast<std::size_t>(e)]);
          for (std::size_t k = 0; k < K; ++k) sum[k] += a * xj[k];
        }
      }
      for (std::size_t k = 0; k < K; ++k) {
        const std::size_t q = K * i + k;
        y[q] = sum[k];
        if (d1) (*d1)[k] += sum[k] * w1[q];
        if (d2) (*d2)[k] += sum[k] * sum[k];
        if (d3) (*d3)[k] += w1[q] * w1[q];
      }
    }
  }

  /// Sums over the ranks, in place (nothing on one).
  template <std::size_t K, std::size_t M>
  void reduce(std::array<std::array<double, K>*, M> sums) const {
    if (layout == nullptr || layout->ranks() == 1) return;
    std::array<double, K * M> all{};
    for (std::size_t m = 0; m < M; ++m)
      std::copy(sums[m]->begin(), sums[m]->end(), all.begin() + static_cast<long>(K * m));
    MPI_Allreduce(MPI_IN_PLACE, all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM,
                  layout->comm());
    for (std::size_t m = 0; m < M; ++m) {
      std::copy(all.begin() + static_cast<long>(K * m),
                all.begin() + static_cast<long>(K * (m + 1)), sums[m]->begin());
    }
  }

  /// Lockstep BiCGStab for the lanes `state` marks Active, at most `limit` iterations; the
  /// others keep their x. Throws on divergence, unless the factors are `stale` (kept from an
  /// earlier matrix): the lane is then marked Diverged, its x to be restored by the caller.
  template <std::size_t K>
  void run(std::array<State, K>& state, int limit, double rtol, double atol, bool stale,
           const std::string& name) {
    // r = b - A x, rhat = r, p = v = 0
    std::array<double, K> bb{}, rr{};
    product<K>(x.data(), r.data(), nullptr, nullptr, nullptr, nullptr);
    for (std::size_t q = 0; q < K * n; ++q) {
      r[q] = b[q] - r[q];
      bb[q % K] += b[q] * b[q];
      rr[q % K] += r[q] * r[q];
    }
    reduce<K, 2>({&bb, &rr});
    rhat = r;
    std::fill(p.begin(), p.end(), 0.0);
    std::fill(v.begin(), v.end(), 0.0);
    const auto fail = [&](std::size_t k, const std::string& why) {
      throw LinearSolveError("linear solver '" + name + "' (component " + std::to_string(k) +
                                 ") diverged (" + why + ")",
                             false);
    };
    bool any = false;
    for (std::size_t k = 0; k < K; ++k) {
      State& st = state[k];
      if (st.lane != Lane::Active) continue;
      st.start = st.norm = std::sqrt(rr[k]);
      // PETSc's default test relative to ||b||, or to the initial residual where b = 0 (its
      // "nonzero initial guess and zero right-hand side")
      st.bnorm = bb[k] > 0.0 ? std::sqrt(bb[k]) : st.start;
      st.ttol = std::max(rtol * st.bnorm, atol);
      st.its = 0;
      st.rho = rr[k];
      st.rho_old = st.alpha = st.omega = 1.0;
      if (!std::isfinite(st.start)) fail(k, "the initial residual is not finite");
      if (st.start <= st.ttol) {
        st.lane = Lane::Converged;
      } else if (st.rho == 0.0) {
        st.lane = Lane::Broken;
      } else {
        any = true;
      }
    }
    for (int it = 1; it <= limit && any; ++it) {
      std::array<double, K> beta{}, omega_old{}, alpha{}, omega{};
      for (std::size_t k = 0; k < K; ++k) {
        const State& st = state[k];
        if (st.lane != Lane::Active) continue;  // p = r, and no move below
        beta[k] = (st.rho / st.rho_old) * (st.alpha / st.omega);
        omega_old[k] = st.omega;
      }
      precondition<K>(r.data(), p.data(), v.data(), beta, omega_old, p.data(), phat.data());
      std::array<double, K> d1{};
      product<K>(phat.data(), v.data(), rhat.data(), &d1, nullptr, nullptr);
      reduce<K, 1>({&d1});
      for (std::size_t k = 0; k < K; ++k) {
        State& st = state[k];
        if (st.lane != Lane::Active) continue;
        if (d1[k] == 0.0) {
          st.lane = Lane::Broken;
          continue;
        }
        alpha[k] = st.rho / d1[k];
      }
      precondition<K>(r.data(), nullptr, v.data(), alpha, alpha, s.data(), shat.data());
      std::array<double, K> ts{}, tt{}, ss{};
      product<K>(shat.data(), t.data(), s.data(), &ts, &tt, &ss);
      reduce<K, 3>({&ts, &tt, &ss});
      for (std::size_t k = 0; k < K; ++k) {
        State& st = state[k];
        if (st.lane != Lane::Active) {
          alpha[k] = 0.0;
          continue;
        }
        if (tt[k] == 0.0) {
          // t = 0: with s = 0 too, x + alpha phat solves the system (PETSc's BiCGStab tries
          // it); otherwise the recurrence broke down
          if (ss[k] != 0.0) {
            st.lane = Lane::Broken;
            alpha[k] = 0.0;
          }
          continue;
        }
        omega[k] = ts[k] / tt[k];
      }
      std::array<double, K> norm2{}, rho{};
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < K; ++k) {
          const std::size_t q = K * i + k;
          x[q] += alpha[k] * phat[q] + omega[k] * shat[q];
          const double rq = s[q] - omega[k] * t[q];
          r[q] = rq;
          norm2[k] += rq * rq;
          rho[k] += rq * rhat[q];
        }
      }
      reduce<K, 2>({&norm2, &rho});
      any = false;
      for (std::size_t k = 0; k < K; ++k) {
        State& st = state[k];
        if (st.lane != Lane::Active) continue;
        st.its = it;
        st.norm = std::sqrt(norm2[k]);
        const bool finite = std::isfinite(st.norm);
        if (finite && st.norm <= st.ttol) {
          st.lane = Lane::Converged;
          continue;
        }
        if (!finite || (st.norm >= shared_matrix::divergence * st.bnorm &&
                        st.norm >= shared_matrix::divergence * st.start)) {
          if (stale) {
            st.lane = Lane::Diverged;  // frozen (its x restored and solved again)
            continue;
          }
          fail(k, finite ? "the residual grew 1e5 times over" : "the residual is not finite");
        }
        st.rho_old = st.rho;
        st.rho = rho[k];
        st.alpha = alpha[k];
        st.omega = omega[k];
        // Two departures from PETSc's BiCGStab, both where it cannot go on: omega = 0 (t
        // orthogonal to s) would make the next beta infinite, which PETSc meets as a non-finite
        // residual and LinearSolver throws; a new rho = 0 is taken as the breakdown it makes
        // one iteration later in PETSc. Either way PETSc then solves the component again.
        if (st.rho == 0.0 || st.omega == 0.0) {
          st.lane = Lane::Broken;
          continue;
        }
        any = true;
      }
    }
    for (State& st : state) {
      if (st.lane == Lane::Active) st.lane = Lane::Exhausted;
    }
  }

  /// run() on the K lanes `lane_of` lists, packed side by side in the vectors (slot j holds
  /// lane lane_of[j]); `state` by lane.
  template <std::size_t K>
  void run_lanes(std::array<State, L>& state, const std::array<std::size_t, L>& lane_of, int limit,
                 double rtol, double atol, bool stale, const std::string& name) {
    std::array<State, K> packed;
    for (std::size_t j = 0; j < K; ++j) packed[j] = state[lane_of[j]];
    run<K>(packed, limit, rtol, atol, stale, name);
    for (std::size_t j = 0; j < K; ++j) state[lane_of[j]] = packed[j];
  }
  void run_active(std::size_t k, std::array<State, L>& state,
                  const std::array<std::size_t, L>& lane_of, int limit, double rtol, double atol,
                  bool stale, const std::string& name) {
    if (k == 1) run_lanes<1>(state, lane_of, limit, rtol, atol, stale, name);
    if (k == 2) run_lanes<2>(state, lane_of, limit, rtol, atol, stale, name);
    if (k == 3) run_lanes<3>(state, lane_of, limit, rtol, atol, stale, name);
  }
};

}  // namespace carena::flow
