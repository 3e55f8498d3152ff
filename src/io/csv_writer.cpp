#include "io/csv_writer.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace carena::io {

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<Column> columns, bool append)
    : file_(file), width_(columns.size()) {
  const bool continuing = append && std::filesystem::exists(file);
  out_.open(file, continuing ? std::ios::app : std::ios::trunc);
  if (!out_) throw Error("cannot write " + file.string());
  if (!continuing) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      out_ << (i ? "," : "") << columns[i].name << " [" << columns[i].unit << "]";
    }
    out_ << "\n";
  }
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != width_) {
    throw Error(
        fmt::format("{}: row of {} values for {} columns", file_.string(), values.size(), width_));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    out_ << (i ? "," : "") << fmt::format("{:.10g}", values[i]);
  }
  out_ << "\n";
  out_.flush();
}

void cut_history(const std::filesystem::path& file, long last) {
  if (!std::filesystem::exists(file)) return;
  std::ifstream in(file);
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (header ||
        (!line.empty() && std::stod(line.substr(0, line.find(','))) <= static_cast<double>(last)))
      kept += line + "\n";
    header = false;
  }
  in.close();
  const std::filesystem::path tmp = file.string() + ".tmp";
  std::ofstream(tmp, std::ios::trunc) << kept;
  std::filesystem::rename(tmp, file);
}

}  // namespace carena::io
