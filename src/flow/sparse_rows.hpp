// A sparse matrix built row by row (compressed rows), handed to a LinearSolver. Entries of the
// same column within a row are summed; zero entries are kept so that the pattern can be fixed.
#pragma once

#include <cstddef>
#include <vector>

namespace carena::flow {

class SparseRows {
 public:
  explicit SparseRows(std::size_t rows = 0) { reset(rows); }
  /// Rows and columns 0..rows-1, and the columns from `rows` to `columns` - 1 that stand for
  /// unknowns stored on no row here (other ranks' overset donors, OversetRows::columns()).
  void reset(std::size_t rows, std::size_t columns = 0);
  /// Starts row `r`; rows must be started in increasing order, each once.
  void begin_row(std::size_t r);
  /// Adds `value` at column `col` of the current row (inline: the assembly's innermost call).
  void add(long col, double value) {
    if (col < 0) negative_column();
    if (appended_) mixed_use();
    int& at = where_[static_cast<std::size_t>(col)];
    if (at >= 0) {
      values_[static_cast<std::size_t>(at)] += value;
      return;
    }
    at = static_cast<int>(cols_.size());
    cols_.push_back(static_cast<int>(col));
    values_.push_back(value);
  }
  /// The place (in values()) of the current row's entry at column `col` if add() made it, else
  /// -1; entry() is its value (a place, not a pointer: append() may move the values).
  long find(long col) const {
    if (col < 0 || static_cast<std::size_t>(col) >= where_.size()) return -1;
    const int at = where_[static_cast<std::size_t>(col)];
    return at >= ptr_[current_] && static_cast<std::size_t>(at) < cols_.size() &&
                   cols_[static_cast<std::size_t>(at)] == col
               ? at
               : -1;
  }
  double& entry(long place) { return values_[static_cast<std::size_t>(place)]; }
  /// Entries of the current row so far.
  std::size_t row_size() const { return cols_.size() - static_cast<std::size_t>(ptr_[current_]); }
  /// Appends an entry at column `col`, which the current row must not hold yet, without the
  /// column index add() keeps (a stencil whose columns are known to be distinct: the
  /// index's entries at the stencil's far offsets would stream through memory on a large
  /// grid). The row takes no add() after it (that would not find these columns: it throws).
  void append(long col, double value) {
    if (col < 0) negative_column();
    if (!appended_) {
      appended_ = true;
      indexed_end_ = cols_.size();
    }
    cols_.push_back(static_cast<int>(col));
    values_.push_back(value);
  }
  /// Closes the last row; call before reading the matrix.
  void finish();

  std::size_t rows() const { return ptr_.size() - 1; }
  const std::vector<int>& ptr() const { return ptr_; }
  const std::vector<int>& cols() const { return cols_; }
  const std::vector<double>& values() const { return values_; }
  /// Diagonal entry of row r (0 if absent).
  double diagonal(std::size_t r) const;
  /// y = A x (x holds every column: the rows' points, then any further columns).
  void multiply(const std::vector<double>& x, std::vector<double>& y) const;

 private:
  std::vector<int> ptr_;
  std::vector<int> cols_;
  std::vector<double> values_;
  std::vector<int> where_;  ///< position of a column within the current row, -1 if absent
  std::size_t current_ = 0;
  bool appended_ = false;        ///< the current row has appended entries
  std::size_t indexed_end_ = 0;  ///< where they begin (the entries before are in where_)
  [[noreturn]] static void negative_column();
  [[noreturn]] static void mixed_use();
};

}  // namespace carena::flow
