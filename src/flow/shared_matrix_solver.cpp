#include "flow/shared_matrix_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"

namespace carena::flow {

namespace {

constexpr auto L = static_cast<std::size_t>(SharedMatrixSolver::lanes);
/// PETSc's zero-pivot test of a factorization without a shift: |pivot| <= zero_pivot, PCFactor's
/// default of 100 machine epsilons.
constexpr double zero_pivot = 2.220446049250313e-14;
/// PETSc's default divergence tolerance (relative, as LinearSolver's test takes it).
constexpr double divergence = 1e5;

/// Where a component's recurrence stands. Exhausted: at its iteration limit short of the
/// tolerance; Diverged: its residual grew 1e5 times over or turned non-finite with kept factors
/// (the solve is redone with factors of its own matrix, as LinearSolver redoes any failed solve
/// with a kept preconditioner; with its own factors that throws).
enum class Lane { Active, Converged, Exhausted, Diverged, Broken };

}  // namespace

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
  std::vector<int> pattern_ptr, pattern_cols;  ///< the SparseRows pattern it was built from
  // ILU(0) on the matrix's pattern: L (unit diagonal) and U (off the diagonal) apart, so that
  // each sweep reads only its own factor; the inverse pivots.
  std::vector<int> lptr, lcol, uptr, ucol;
  std::vector<double> lval, uval, inv_pivot, work;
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
      for (int e2 = lptr[i]; e2 < lptr[i + 1]; ++e2) {
        const double l = lval[static_cast<std::size_t>(e2)];
        const double* yj = out + K * static_cast<std::size_t>(lcol[static_cast<std::size_t>(e2)]);
        for (std::size_t k = 0; k < K; ++k) y[k] -= l * yj[k];
      }
      for (std::size_t k = 0; k < K; ++k) out[K * i + k] = y[k];
    }
    for (std::size_t i = n; i-- > 0;) {
      std::array<double, K> y{};
      for (std::size_t k = 0; k < K; ++k) y[k] = out[K * i + k];
      for (int e2 = uptr[i]; e2 < uptr[i + 1]; ++e2) {
        const double u = uval[static_cast<std::size_t>(e2)];
        const double* xj = out + K * static_cast<std::size_t>(ucol[static_cast<std::size_t>(e2)]);
        for (std::size_t k = 0; k < K; ++k) y[k] -= u * xj[k];
      }
      for (std::size_t k = 0; k < K; ++k) out[K * i + k] = y[k] * inv_pivot[i];
    }
  }

  /// y = A x; d1 += y . w1, d2 += y . y, d3 += w1 . w1 per lane (those asked for).
  template <std::size_t K>
  void product(const double* xv, double* y, const double* w1, std::array<double, K>* d1,
               std::array<double, K>* d2, std::array<double, K>* d3) const {
    const bool ghosts = !gcol.empty();
    if (ghosts) layout->exchange_unknowns(xv, K, halo);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, K> sum{};
      for (int e = ptr[i]; e < ptr[i + 1]; ++e) {
        const double a = val[static_cast<std::size_t>(e)];
        const double* xj = xv + K * static_cast<std::size_t>(col[static_cast<std::size_t>(e)]);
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
        if (!finite || (st.norm >= divergence * st.bnorm && st.norm >= divergence * st.start)) {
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

bool SharedMatrixSolver::applies(const LinearSolverSettings& settings,
                                 const std::vector<std::string>& prefixes) {
  if (!settings.fused || settings.ksp != "bcgs" || settings.pc != "bjacobi") return false;
  return std::none_of(prefixes.begin(), prefixes.end(), petsc_options_given);
}

SharedMatrixSolver::SharedMatrixSolver(std::string name, LinearSolverSettings settings)
    : name_(std::move(name)), settings_(std::move(settings)), impl_(std::make_unique<Impl>()) {}

SharedMatrixSolver::~SharedMatrixSolver() = default;

void SharedMatrixSolver::reset() {
  impl_ = std::make_unique<Impl>();
}

void SharedMatrixSolver::set_matrix(const SparseRows& m, bool keep_preconditioner) {
  Impl& s = *impl_;
  const bool first = s.n == 0;
  if (!first && (m.ptr() != s.pattern_ptr || m.cols() != s.pattern_cols)) {
    throw Error("linear solver '" + name_ + "': the matrix pattern changed");
  }
  if (first) {
    if (layout_ && layout_->size() != m.rows()) {
      throw Error("linear solver '" + name_ + "': the matrix has " + std::to_string(m.rows()) +
                  " rows, the layout stores " + std::to_string(layout_->size()) + " points");
    }
    const std::size_t n = layout_ ? layout_->unknowns() : m.rows();
    const long first_unknown = layout_ ? layout_->first_unknown() : 0;
    // a stored point's unknown among this rank's (the identity without a layout), -1 for a
    // point with none, -2 for another rank's
    const auto unknown = [&](std::size_t q) -> long {
      if (!layout_) return static_cast<long>(q);
      const long u = layout_->unknown(q);
      if (u < 0) return -1;
      const long local = u - first_unknown;
      return local >= 0 && static_cast<std::size_t>(local) < n ? local : -2;
    };
    // Each entry's row and column as unknowns (another rank's point's column as n + its stored
    // point), the entries of one place summed.
    std::vector<long> row_of(m.cols().size(), -1), col_of(m.cols().size(), -1);
    for (std::size_t q = 0; q < m.rows(); ++q) {
      const int begin = m.ptr()[q], end = m.ptr()[q + 1];
      if (begin == end) continue;
      if (layout_ && !layout_->owned(q)) {
        throw Error("linear solver '" + name_ + "': a row for a point that is not owned");
      }
      for (int k = begin; k < end; ++k) {
        const auto uk = static_cast<std::size_t>(k);
        const auto c = static_cast<std::size_t>(m.cols()[uk]);
        if (c >= m.rows()) {
          throw Error("linear solver '" + name_ + "': column " + std::to_string(c) +
                      " lies past the stored points");
        }
        row_of[uk] = unknown(q);
        const long u = unknown(c);
        col_of[uk] = u == -2 ? static_cast<long>(n + c) : u;
      }
    }
    std::vector<std::size_t> order(m.cols().size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return row_of[a] != row_of[b] ? row_of[a] < row_of[b] : col_of[a] < col_of[b];
    });
    s.place.assign(m.cols().size(), -1);
    s.ptr.assign(n + 1, 0);
    s.gptr.assign(n + 1, 0);
    s.col.clear();
    s.gcol.clear();
    long last_row = -1, last_col = -1;
    for (const std::size_t k : order) {
      if (row_of[k] < 0 || col_of[k] < 0) continue;  // (PETSc's COO drops them too)
      const bool ghost = col_of[k] >= static_cast<long>(n);
      if (row_of[k] != last_row || col_of[k] != last_col) {
        auto& cols = ghost ? s.gcol : s.col;
        cols.push_back(static_cast<int>(ghost ? col_of[k] - static_cast<long>(n) : col_of[k]));
        ++(ghost ? s.gptr : s.ptr)[static_cast<std::size_t>(row_of[k]) + 1];
        last_row = row_of[k];
        last_col = col_of[k];
      }
      s.place[k] =
          ghost ? -2 - (static_cast<int>(s.gcol.size()) - 1) : static_cast<int>(s.col.size()) - 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (s.ptr[i + 1] == 0) {
        throw Error("linear solver '" + name_ + "': unknown " + std::to_string(i) + " has no row");
      }
      s.ptr[i + 1] += s.ptr[i];
      s.gptr[i + 1] += s.gptr[i];
    }
    s.val.assign(s.col.size(), 0.0);
    s.gval.assign(s.gcol.size(), 0.0);
    s.halo.assign(s.gcol.empty() ? 0 : L * m.rows(), 0.0);
    s.layout = layout_;
    // the factors' pattern: L left of the diagonal, U right of it
    s.diag.assign(n, -1);
    s.lptr.assign(n + 1, 0);
    s.uptr.assign(n + 1, 0);
    s.lcol.clear();
    s.ucol.clear();
    for (std::size_t i = 0; i < n; ++i) {
      for (int e = s.ptr[i]; e < s.ptr[i + 1]; ++e) {
        const auto c = static_cast<std::size_t>(s.col[static_cast<std::size_t>(e)]);
        if (c < i) s.lcol.push_back(static_cast<int>(c));
        if (c == i) s.diag[i] = e;
        if (c > i) s.ucol.push_back(static_cast<int>(c));
      }
      if (s.diag[i] < 0) {
        throw Error("linear solver '" + name_ + "': row " + std::to_string(i) +
                    " has no diagonal entry (ILU(0) needs one)");
      }
      s.lptr[i + 1] = static_cast<int>(s.lcol.size());
      s.uptr[i + 1] = static_cast<int>(s.ucol.size());
    }
    s.lval.assign(s.lcol.size(), 0.0);
    s.uval.assign(s.ucol.size(), 0.0);
    s.inv_pivot.assign(n, 0.0);
    s.marker.assign(n, -1);
    for (auto* w : {&s.b, &s.x, &s.x0, &s.r, &s.rhat, &s.p, &s.phat, &s.v, &s.s, &s.shat, &s.t})
      w->assign(L * n, 0.0);
    s.pattern_ptr = m.ptr();
    s.pattern_cols = m.cols();
    s.n = n;  // (last: a pattern that failed above is not taken for the solver's)
  }
  std::fill(s.val.begin(), s.val.end(), 0.0);
  std::fill(s.gval.begin(), s.gval.end(), 0.0);
  for (std::size_t k = 0; k < s.place.size(); ++k) {
    const int at = s.place[k];
    if (at >= 0) s.val[static_cast<std::size_t>(at)] += m.values()[k];
    if (at <= -2) s.gval[static_cast<std::size_t>(-2 - at)] += m.values()[k];
  }
  s.last = &m;
  const bool keep = keep_preconditioner && s.factored;
  if (!keep) s.factored = false;  // factored at the next solve
  s.kept = keep;
}

void SharedMatrixSolver::factor() {
  Impl& s = *impl_;
  s.factored = false;  // until every row is done (a zero pivot leaves none)
  s.work = s.val;
  // The first bad pivot: 1 not finite, 2 zero (its row and value); every rank learns the worst
  // before any throws (each factors its own block).
  int bad = 0;
  std::size_t bad_row = 0;
  double bad_pivot = 0.0;
  for (std::size_t i = 0; i < s.n && bad == 0; ++i) {
    const auto begin = static_cast<std::size_t>(s.ptr[i]),
               end = static_cast<std::size_t>(s.ptr[i + 1]);
    for (std::size_t e = begin; e < end; ++e)
      s.marker[static_cast<std::size_t>(s.col[e])] = static_cast<int>(e);
    const auto d = static_cast<std::size_t>(s.diag[i]);
    for (std::size_t e = begin; e < d; ++e) {
      const auto j = static_cast<std::size_t>(s.col[e]);
      const double l = (s.work[e] *= s.inv_pivot[j]);
      for (auto f = static_cast<std::size_t>(s.diag[j]) + 1;
           f < static_cast<std::size_t>(s.ptr[j + 1]); ++f) {
        const int at = s.marker[static_cast<std::size_t>(s.col[f])];
        if (at >= 0) s.work[static_cast<std::size_t>(at)] -= l * s.work[f];
      }
    }
    const double pivot = s.work[d];
    if (!std::isfinite(pivot) || std::abs(pivot) <= zero_pivot) {
      bad = std::isfinite(pivot) ? 2 : 1;
      bad_row = i;
      bad_pivot = pivot;
      break;
    }
    s.inv_pivot[i] = 1.0 / pivot;
    for (std::size_t e = begin; e < end; ++e) s.marker[static_cast<std::size_t>(s.col[e])] = -1;
    std::copy(s.work.begin() + static_cast<long>(begin), s.work.begin() + static_cast<long>(d),
              s.lval.begin() + s.lptr[i]);
    std::copy(s.work.begin() + static_cast<long>(d) + 1, s.work.begin() + static_cast<long>(end),
              s.uval.begin() + s.uptr[i]);
  }
  int worst = bad;
  if (layout_ && layout_->ranks() > 1) {
    MPI_Allreduce(&bad, &worst, 1, MPI_INT, MPI_MAX, layout_->comm());
  }
  if (worst == 1) {
    throw LinearSolveError(
        bad == 1 ? fmt::format("linear solver '{}' diverged (the pivot of row {} of the ILU(0) "
                               "factorization is not finite)",
                               name_, bad_row)
                 : fmt::format("linear solver '{}' diverged (a pivot of another rank's ILU(0) "
                               "factorization is not finite)",
                               name_),
        false);
  }
  if (worst == 2) {
    throw LinearSolveError(
        bad == 2 ? fmt::format("linear solver '{}' diverged (the preconditioner failed: zero "
                               "pivot {:g} in row {} of the ILU(0) factorization)",
                               name_, bad_pivot, bad_row)
                 : fmt::format("linear solver '{}' diverged (the preconditioner failed: zero "
                               "pivot in another rank's ILU(0) factorization)",
                               name_),
        true);
  }
  s.factored = true;
  s.kept = false;
  s.fresh = 0;
}

std::array<LinearSolveResult, SharedMatrixSolver::lanes> SharedMatrixSolver::solve(
    const std::array<const std::vector<double>*, lanes>& b,
    const std::array<std::vector<double>*, lanes>& x, bool intermediate) {
  Impl& s = *impl_;
  if (s.n == 0 || s.last == nullptr) throw Error("linear solver '" + name_ + "': no matrix");
  const double rtol = intermediate && settings_.rtol_intermediate > 0.0
                          ? settings_.rtol_intermediate
                          : settings_.rtol;
  if (!s.factored) factor();
  // each unknown's stored point (the identity without a layout)
  std::vector<std::size_t> identity;
  if (!layout_) {
    identity.resize(s.n);
    std::iota(identity.begin(), identity.end(), std::size_t{0});
  }
  const std::vector<std::size_t>& points = layout_ ? layout_->owned_points() : identity;
  // The components with something to solve: a zero right-hand side from a zero guess (the third
  // component of a one-cell-thick grid) is solved as it stands, and the others are packed side
  // by side, so that every pass carries only them.
  std::array<int, L> idle{};
  for (std::size_t k = 0; k < L; ++k) {
    idle[k] = 1;
    for (std::size_t i = 0; i < s.n && idle[k] != 0; ++i)
      idle[k] = (*b[k])[points[i]] == 0.0 && (*x[k])[points[i]] == 0.0 ? 1 : 0;
  }
  if (layout_ && layout_->ranks() > 1) {
    MPI_Allreduce(MPI_IN_PLACE, idle.data(), static_cast<int>(L), MPI_INT, MPI_MIN,
                  layout_->comm());
  }
  std::array<std::size_t, L> lane_of{}, slot_of{};
  std::size_t active = 0;
  for (std::size_t k = 0; k < L; ++k) {
    if (idle[k] != 0) continue;
    slot_of[k] = active;
    lane_of[active++] = k;
  }
  for (std::size_t i = 0; i < s.n; ++i) {
    for (std::size_t j = 0; j < active; ++j) {
      s.b[active * i + j] = (*b[lane_of[j]])[points[i]];
      s.x[active * i + j] = (*x[lane_of[j]])[points[i]];
    }
  }
  s.x0 = s.x;
  std::array<Impl::State, L> state{};
  for (std::size_t k = 0; k < L; ++k) state[k].lane = idle[k] != 0 ? Lane::Converged : Lane::Active;
  // A kept preconditioner gets a few more iterations than the most a solve took with one built
  // for its own matrix (LinearSolver's rule); past them it is rebuilt and the lanes it failed
  // start again from their initial guess.
  const bool kept = s.kept;
  const int limit =
      kept ? std::min(settings_.max_iterations, 2 * s.fresh + 5) : settings_.max_iterations;
  s.run_active(active, state, lane_of, limit, rtol, settings_.atol, kept, name_);
  std::array<int, L> earlier{};  // iterations of a first try with kept factors, redone
  std::array<bool, L> redone{};
  const auto failed = [](const Impl::State& st) {
    return st.lane == Lane::Exhausted || st.lane == Lane::Diverged;
  };
  if (kept && std::any_of(state.begin(), state.end(), failed)) {
    if (++rebuilt_ == 1 || rebuilt_ % 100 == 0) {
      log().info(
          "linear solver '{}': a kept preconditioner did not converge in {} iterations; "
          "rebuilt for its matrix; {} such solve(s) so far",
          name_, limit, rebuilt_);
    }
    factor();
    for (std::size_t k = 0; k < L; ++k) {
      if (!failed(state[k])) continue;  // done: run() leaves it alone
      earlier[k] = state[k].its;
      redone[k] = true;
      state[k].lane = Lane::Active;
      const std::size_t j = slot_of[k];
      for (std::size_t i = 0; i < s.n; ++i) s.x[active * i + j] = s.x0[active * i + j];
    }
    s.run_active(active, state, lane_of, settings_.max_iterations, rtol, settings_.atol, false,
                 name_);
  }
  std::array<LinearSolveResult, L> out{};
  for (std::size_t k = 0; k < L; ++k) {
    const Impl::State& st = state[k];
    std::vector<double>& xk = *x[k];
    if (idle[k] != 0) {  // x = 0 solves A x = 0 (the residual 0, PETSc's answer too)
      out[k].converged = true;
      out[k].residual = out[k].initial_residual = 0.0;
      if (layout_) layout_->exchange(xk);
      continue;
    }
    const std::size_t j = slot_of[k];
    if (st.lane == Lane::Broken) {
      // PETSc from the same initial guess (BiCGStab, GMRES where that breaks down too)
      if (breakdowns_++ == 0) {
        log().info(
            "linear solver '{}': the three-component BiCGStab broke down; PETSc's KSP solves "
            "such components again (not logged again)",
            name_);
      }
      if (!s.fallback) {
        s.fallback = std::make_unique<LinearSolver>(name_ + "_fallback", settings_);
        if (layout_) s.fallback->set_layout(*layout_);
      }
      s.fallback->set_matrix(*s.last);
      for (std::size_t i = 0; i < s.n; ++i) xk[points[i]] = s.x0[active * i + j];
      // its own counts join this solver's (a stop at the limit, a breakdown into GMRES)
      const long stops = s.fallback->unconverged(), gmres = s.fallback->breakdowns();
      out[k] = s.fallback->solve(*b[k], xk, intermediate);
      unconverged_ += s.fallback->unconverged() - stops;
      breakdowns_ += s.fallback->breakdowns() - gmres;
      // (the iterations before the breakdown count too, where LinearSolver's own fallback from
      // BiCGStab to GMRES counts GMRES's alone)
      out[k].iterations += earlier[k] + st.its;
      out[k].initial_residual = st.start;
      continue;
    }
    for (std::size_t i = 0; i < s.n; ++i) xk[points[i]] = s.x[active * i + j];
    if (layout_) layout_->exchange(xk);
    out[k].iterations = earlier[k] + st.its;
    out[k].residual = st.norm;
    out[k].initial_residual = st.start;
    out[k].converged = st.lane == Lane::Converged;
    if (!kept || redone[k]) s.fresh = std::max(s.fresh, st.its);
    if (st.lane == Lane::Exhausted && (++unconverged_ == 1 || unconverged_ % 100 == 0)) {
      log().warn(
          "linear solver '{}': stopped at its {} iterations short of its tolerance (rtol {:.1e}, "
          "residual norm {:.3e}); {} such solve(s) so far (max_iterations of its solver section)",
          name_, st.its, rtol, st.norm, unconverged_);
    }
  }
  return out;
}

}  // namespace carena::flow
