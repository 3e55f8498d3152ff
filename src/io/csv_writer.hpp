// CSV time histories: a header naming each quantity with its unit ("t [s]"), then one row per
// call. Rows are flushed so a running case can be watched.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace carena::io {

class CsvWriter {
 public:
  struct Column {
    std::string name;
    std::string unit;  ///< "-" for dimensionless
  };
  /// Creates the file (append = true continues an existing history on restart).
  CsvWriter(const std::filesystem::path& file, std::vector<Column> columns, bool append = false);
  void row(const std::vector<double>& values);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::size_t width_;
  std::ofstream out_;
};

/// Keeps the header and the rows whose first column (the step) is at most `last` of a CSV
/// history, rewritten through a temporary file (a resumed run drops the rows written after its
/// checkpoint). Nothing happens when the file does not exist.
void cut_history(const std::filesystem::path& file, long last);

}  // namespace carena::io
