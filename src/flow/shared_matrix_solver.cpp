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

constexpr int L = SharedMatrixSolver::lanes;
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
  std::size_t n = 0;  ///< unknowns
  // The matrix in the unknowns' numbering, each row's columns ascending: PETSc's matrix on one
  // rank (entries that meet in one place summed, columns of points with no unknown dropped).
  std::vector<int> ptr, col, diag;
  std::vector<double> val;
  std::vector<int> place;  ///< SparseRows entry -> its place in val (-1: dropped)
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
  void precondition(const double* a, double* c, const double* e, const std::array<double, L>& f,
                    const std::array<double, L>& g, double* store, double* out) const {
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, L> y{};
      for (int k = 0; k < L; ++k) {
        const std::size_t q = L * i + static_cast<std::size_t>(k);
        const auto uk = static_cast<std::size_t>(k);
        const double w = c ? a[q] + f[uk] * (c[q] - g[uk] * e[q]) : a[q] - f[uk] * e[q];
        store[q] = w;
        y[uk] = w;
      }
      for (int e2 = lptr[i]; e2 < lptr[i + 1]; ++e2) {
        const double l = lval[static_cast<std::size_t>(e2)];
        const double* yj = out + L * static_cast<std::size_t>(lcol[static_cast<std::size_t>(e2)]);
        for (std::size_t k = 0; k < L; ++k) y[k] -= l * yj[k];
      }
      for (std::size_t k = 0; k < L; ++k) out[L * i + k] = y[k];
    }
    for (std::size_t i = n; i-- > 0;) {
      std::array<double, L> y{};
      for (std::size_t k = 0; k < L; ++k) y[k] = out[L * i + k];
      for (int e2 = uptr[i]; e2 < uptr[i + 1]; ++e2) {
        const double u = uval[static_cast<std::size_t>(e2)];
        const double* xj = out + L * static_cast<std::size_t>(ucol[static_cast<std::size_t>(e2)]);
        for (std::size_t k = 0; k < L; ++k) y[k] -= u * xj[k];
      }
      for (std::size_t k = 0; k < L; ++k) out[L * i + k] = y[k] * inv_pivot[i];
    }
  }

  /// y = A x; d1 += y . w1, d2 += y . y, d3 += w1 . w1 per lane (those asked for).
  void product(const double* xv, double* y, const double* w1, std::array<double, L>* d1,
               std::array<double, L>* d2, std::array<double, L>* d3) const {
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, L> sum{};
      for (int e = ptr[i]; e < ptr[i + 1]; ++e) {
        const double a = val[static_cast<std::size_t>(e)];
        const double* xj = xv + L * static_cast<std::size_t>(col[static_cast<std::size_t>(e)]);
        for (std::size_t k = 0; k < L; ++k) sum[k] += a * xj[k];
      }
      for (std::size_t k = 0; k < L; ++k) {
        const std::size_t q = L * i + k;
        y[q] = sum[k];
        if (d1) (*d1)[k] += sum[k] * w1[q];
        if (d2) (*d2)[k] += sum[k] * sum[k];
        if (d3) (*d3)[k] += w1[q] * w1[q];
      }
    }
  }

  /// Lockstep BiCGStab for the lanes `state` marks Active, at most `limit` iterations; the
  /// others keep their x. Throws on divergence, unless the factors are `stale` (kept from an
  /// earlier matrix): the lane is then marked Diverged, its x to be restored by the caller.
  void run(std::array<State, L>& state, int limit, double rtol, double atol, bool stale,
           const std::string& name) {
    // r = b - A x, rhat = r, p = v = 0
    std::array<double, L> bb{}, rr{};
    product(x.data(), r.data(), nullptr, nullptr, nullptr, nullptr);
    for (std::size_t q = 0; q < L * n; ++q) {
      r[q] = b[q] - r[q];
      bb[q % L] += b[q] * b[q];
      rr[q % L] += r[q] * r[q];
    }
    rhat = r;
    std::fill(p.begin(), p.end(), 0.0);
    std::fill(v.begin(), v.end(), 0.0);
    const auto fail = [&](std::size_t k, const std::string& why) {
      throw LinearSolveError("linear solver '" + name + "' (component " + std::to_string(k) +
                                 ") diverged (" + why + ")",
                             false);
    };
    bool any = false;
    for (std::size_t k = 0; k < L; ++k) {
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
      std::array<double, L> beta{}, omega_old{}, alpha{}, omega{};
      for (std::size_t k = 0; k < L; ++k) {
        const State& st = state[k];
        if (st.lane != Lane::Active) continue;  // p = r, and no move below
        beta[k] = (st.rho / st.rho_old) * (st.alpha / st.omega);
        omega_old[k] = st.omega;
      }
      precondition(r.data(), p.data(), v.data(), beta, omega_old, p.data(), phat.data());
      std::array<double, L> d1{};
      product(phat.data(), v.data(), rhat.data(), &d1, nullptr, nullptr);
      for (std::size_t k = 0; k < L; ++k) {
        State& st = state[k];
        if (st.lane != Lane::Active) continue;
        if (d1[k] == 0.0) {
          st.lane = Lane::Broken;
          continue;
        }
        alpha[k] = st.rho / d1[k];
      }
      precondition(r.data(), nullptr, v.data(), alpha, alpha, s.data(), shat.data());
      std::array<double, L> ts{}, tt{}, ss{};
      product(shat.data(), t.data(), s.data(), &ts, &tt, &ss);
      for (std::size_t k = 0; k < L; ++k) {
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
      std::array<double, L> norm2{}, rho{};
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < L; ++k) {
          const std::size_t q = L * i + k;
          x[q] += alpha[k] * phat[q] + omega[k] * shat[q];
          const double rq = s[q] - omega[k] * t[q];
          r[q] = rq;
          norm2[k] += rq * rq;
          rho[k] += rq * rhat[q];
        }
      }
      any = false;
      for (std::size_t k = 0; k < L; ++k) {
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
};

bool SharedMatrixSolver::applies(const LinearSolverSettings& settings, const Layout& layout,
                                 const std::vector<std::string>& prefixes) {
  if (!settings.fused || settings.ksp != "bcgs" || settings.pc != "bjacobi") return false;
  if (layout.ranks() != 1) return false;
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
    if (layout_ && (layout_->ranks() != 1 || layout_->first_unknown() != 0)) {
      throw Error("linear solver '" + name_ + "': the three-component solver runs on one rank");
    }
    const std::size_t n = layout_ ? layout_->unknowns() : m.rows();
    // a stored point's unknown (the identity without a layout)
    const auto unknown = [&](std::size_t q) {
      return layout_ ? layout_->unknown(q) : static_cast<long>(q);
    };
    // Each entry's row and column as unknowns, the entries of one place summed.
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
        col_of[uk] = unknown(c);
      }
    }
    std::vector<std::size_t> order(m.cols().size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return row_of[a] != row_of[b] ? row_of[a] < row_of[b] : col_of[a] < col_of[b];
    });
    s.place.assign(m.cols().size(), -1);
    s.ptr.assign(n + 1, 0);
    s.col.clear();
    long last_row = -1, last_col = -1;
    for (const std::size_t k : order) {
      if (row_of[k] < 0 || col_of[k] < 0) continue;  // (PETSc's COO drops them too)
      if (row_of[k] != last_row || col_of[k] != last_col) {
        s.col.push_back(static_cast<int>(col_of[k]));
        ++s.ptr[static_cast<std::size_t>(row_of[k]) + 1];
        last_row = row_of[k];
        last_col = col_of[k];
      }
      s.place[k] = static_cast<int>(s.col.size()) - 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (s.ptr[i + 1] == 0) {
        throw Error("linear solver '" + name_ + "': unknown " + std::to_string(i) + " has no row");
      }
      s.ptr[i + 1] += s.ptr[i];
    }
    s.val.assign(s.col.size(), 0.0);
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
  for (std::size_t k = 0; k < s.place.size(); ++k) {
    if (s.place[k] >= 0) s.val[static_cast<std::size_t>(s.place[k])] += m.values()[k];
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
  for (std::size_t i = 0; i < s.n; ++i) {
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
    if (!std::isfinite(pivot)) {
      throw LinearSolveError(fmt::format("linear solver '{}' diverged (the pivot of row {} of the "
                                         "ILU(0) factorization is not finite)",
                                         name_, i),
                             false);
    }
    if (std::abs(pivot) <= zero_pivot) {
      throw LinearSolveError(fmt::format("linear solver '{}' diverged (the preconditioner failed: "
                                         "zero pivot {:g} in row {} of the ILU(0) factorization)",
                                         name_, pivot, i),
                             true);
    }
    s.inv_pivot[i] = 1.0 / pivot;
    for (std::size_t e = begin; e < end; ++e) s.marker[static_cast<std::size_t>(s.col[e])] = -1;
    std::copy(s.work.begin() + static_cast<long>(begin), s.work.begin() + static_cast<long>(d),
              s.lval.begin() + s.lptr[i]);
    std::copy(s.work.begin() + static_cast<long>(d) + 1, s.work.begin() + static_cast<long>(end),
              s.uval.begin() + s.uptr[i]);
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
  for (std::size_t i = 0; i < s.n; ++i) {
    for (std::size_t k = 0; k < L; ++k) {
      s.b[L * i + k] = (*b[k])[points[i]];
      s.x[L * i + k] = (*x[k])[points[i]];
    }
  }
  s.x0 = s.x;
  std::array<Impl::State, L> state{};
  for (auto& st : state) st.lane = Lane::Active;
  // A kept preconditioner gets a few more iterations than the most a solve took with one built
  // for its own matrix (LinearSolver's rule); past them it is rebuilt and the lanes it failed
  // start again from their initial guess.
  const bool kept = s.kept;
  const int limit =
      kept ? std::min(settings_.max_iterations, 2 * s.fresh + 5) : settings_.max_iterations;
  s.run(state, limit, rtol, settings_.atol, kept, name_);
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
      for (std::size_t i = 0; i < s.n; ++i) s.x[L * i + k] = s.x0[L * i + k];
    }
    s.run(state, settings_.max_iterations, rtol, settings_.atol, false, name_);
  }
  std::array<LinearSolveResult, L> out{};
  for (std::size_t k = 0; k < L; ++k) {
    const Impl::State& st = state[k];
    std::vector<double>& xk = *x[k];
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
      for (std::size_t i = 0; i < s.n; ++i) xk[points[i]] = s.x0[L * i + k];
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
    for (std::size_t i = 0; i < s.n; ++i) xk[points[i]] = s.x[L * i + k];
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
