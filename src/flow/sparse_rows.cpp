#include "flow/sparse_rows.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace carena::flow {

void SparseRows::reset(std::size_t rows, std::size_t columns) {
  ptr_.assign(rows + 1, 0);
  where_.assign(std::max(rows, columns), -1);
  cols_.clear();
  values_.clear();
  current_ = 0;
  appended_ = false;
}

void SparseRows::begin_row(std::size_t r) {
  if (r < current_ || r >= rows()) throw Error("SparseRows: rows out of order");
  for (std::size_t q = current_ + 1; q <= r; ++q) ptr_[q] = static_cast<int>(cols_.size());
  const std::size_t indexed = appended_ ? indexed_end_ : cols_.size();
  for (auto q = static_cast<std::size_t>(ptr_[current_]); q < indexed; ++q) {
    where_[static_cast<std::size_t>(cols_[q])] = -1;
  }
  appended_ = false;
  current_ = r;
  ptr_[r] = static_cast<int>(cols_.size());
}

void SparseRows::negative_column() {
  throw Error("SparseRows: negative column");
}

void SparseRows::mixed_use() {
  throw Error("SparseRows: add() after append() in one row");
}

void SparseRows::finish() {
  for (std::size_t q = current_ + 1; q < ptr_.size(); ++q) ptr_[q] = static_cast<int>(cols_.size());
}

double SparseRows::diagonal(std::size_t r) const {
  for (auto q = static_cast<std::size_t>(ptr_[r]); q < static_cast<std::size_t>(ptr_[r + 1]); ++q) {
    if (static_cast<std::size_t>(cols_[q]) == r) return values_[q];
  }
  return 0.0;
}

void SparseRows::multiply(const std::vector<double>& x, std::vector<double>& y) const {
  y.assign(rows(), 0.0);
  for (std::size_t r = 0; r < rows(); ++r) {
    double s = 0.0;
    for (auto q = static_cast<std::size_t>(ptr_[r]); q < static_cast<std::size_t>(ptr_[r + 1]);
         ++q) {
      s += values_[q] * x[static_cast<std::size_t>(cols_[q])];
    }
    y[r] = s;
  }
}

}  // namespace carena::flow
