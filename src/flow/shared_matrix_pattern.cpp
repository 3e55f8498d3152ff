// SharedMatrixSolver: the matrix's pattern and values in the unknowns' numbering, and its
// ILU(0) factorization.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"
#include "flow/shared_matrix_kernels.hpp"
#include "flow/shared_matrix_solver.hpp"

namespace carena::flow {

using shared_matrix::zero_pivot;

void SharedMatrixSolver::set_matrix(const SparseRows& m, bool keep_preconditioner) {
  Impl& s = *impl_;
  const bool first = s.pattern_ptr.empty();  // (a rank may hold no unknowns)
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
    // every place taken by exactly one entry (no two columns that stand for one unknown in a
    // row): the values are then copied in one pass, without the pass that zeroes them first
    {
      std::vector<int> hits(s.col.size() + s.gcol.size(), 0);
      for (const int at : s.place) {
        if (at >= 0) ++hits[static_cast<std::size_t>(at)];
        if (at <= -2) ++hits[s.col.size() + static_cast<std::size_t>(-2 - at)];
      }
      s.one_to_one = std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; });
    }
    s.halo.assign(layout_ && layout_->ranks() > 1 ? L * m.rows() : 0, 0.0);
    s.layout = layout_;
    // the factors' pattern: L left of the diagonal, U right of it; the rows' shapes
    s.diag.assign(n, -1);
    s.lptr.assign(n + 1, 0);
    s.uptr.assign(n + 1, 0);
    s.shapes.clear();
    s.offsets.clear();
    s.shape_of.assign(n, 0);
    std::map<std::vector<int>, std::uint32_t> known;
    std::vector<int> offset;
    for (std::size_t i = 0; i < n; ++i) {
      offset.clear();
      for (int e = s.ptr[i]; e < s.ptr[i + 1]; ++e) {
        const auto c = static_cast<std::size_t>(s.col[static_cast<std::size_t>(e)]);
        if (c == i) s.diag[i] = e;
        offset.push_back(static_cast<int>(static_cast<long>(c) - static_cast<long>(i)));
      }
      if (s.diag[i] < 0) {
        throw Error("linear solver '" + name_ + "': row " + std::to_string(i) +
                    " has no diagonal entry (ILU(0) needs one)");
      }
      const int at_diag = s.diag[i] - s.ptr[i];
      s.lptr[i + 1] = s.lptr[i] + at_diag;
      s.uptr[i + 1] = s.uptr[i] + static_cast<int>(offset.size()) - at_diag - 1;
      const auto [it, added] =
          known.try_emplace(offset, static_cast<std::uint32_t>(s.shapes.size()));
      if (added) {
        s.shapes.push_back(
            {static_cast<int>(s.offsets.size()), static_cast<int>(offset.size()), at_diag});
        s.offsets.insert(s.offsets.end(), offset.begin(), offset.end());
      }
      s.shape_of[i] = it->second;
    }
    s.lval.assign(static_cast<std::size_t>(s.lptr[n]), 0.0);
    s.uval.assign(static_cast<std::size_t>(s.uptr[n]), 0.0);
    s.inv_pivot.assign(n, 0.0);
    s.marker.assign(n, -1);
    for (auto* w : {&s.b, &s.x, &s.x0, &s.r, &s.rhat, &s.p, &s.phat, &s.v, &s.s, &s.shat, &s.t})
      w->assign(L * n, 0.0);
    s.pattern_ptr = m.ptr();
    s.pattern_cols = m.cols();
    s.n = n;  // (last: a pattern that failed above is not taken for the solver's)
  }
  if (s.one_to_one) {
    for (std::size_t k = 0; k < s.place.size(); ++k) {
      const int at = s.place[k];
      // (0 + v, as the summing copy makes it: a -0 entry becomes +0 both ways)
      if (at >= 0) s.val[static_cast<std::size_t>(at)] = 0.0 + m.values()[k];
      if (at <= -2) s.gval[static_cast<std::size_t>(-2 - at)] = 0.0 + m.values()[k];
    }
  } else {
    std::fill(s.val.begin(), s.val.end(), 0.0);
    std::fill(s.gval.begin(), s.gval.end(), 0.0);
    for (std::size_t k = 0; k < s.place.size(); ++k) {
      const int at = s.place[k];
      if (at >= 0) s.val[static_cast<std::size_t>(at)] += m.values()[k];
      if (at <= -2) s.gval[static_cast<std::size_t>(-2 - at)] += m.values()[k];
    }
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
  std::fill(s.marker.begin(), s.marker.end(), -1);  // (a failed factorization leaves a row's)
  // The first bad pivot: 1 zero, 2 not finite (its row and value); every rank learns the worst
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
      bad = std::isfinite(pivot) ? 1 : 2;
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
  if (worst == 2) {
    throw LinearSolveError(
        bad == 2 ? fmt::format("linear solver '{}' diverged (the pivot of row {} of the ILU(0) "
                               "factorization is not finite)",
                               name_, bad_row)
                 : fmt::format("linear solver '{}' diverged (a pivot of another rank's ILU(0) "
                               "factorization is not finite)",
                               name_),
        false);
  }
  if (worst == 1) {
    throw LinearSolveError(
        bad == 1 ? fmt::format("linear solver '{}' diverged (the preconditioner failed: zero "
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

}  // namespace carena::flow
