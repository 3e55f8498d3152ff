// The motion history of a [flow.body] run: bodies.csv (a row per step: time, eta, nu, the
// fluid's force and moment in the grid's axes), its plot bodies.png and the summary figures.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "core/summary.hpp"
#include "flow/body_coupling.hpp"
#include "io/csv_writer.hpp"

namespace carena::flow {

class BodyHistory {
 public:
  /// Opens `output`/bodies.csv (only on the rank that writes, `writer`); with `resume`, the
  /// rows kept up to the checkpoint's step are read back for the plot and the figures.
  BodyHistory(const std::filesystem::path& output, bool writer, bool resume);
  void row(long step, double t, const BodyCoupling& body);
  /// Largest and last displacement per free degree of freedom into the summary, and the plot.
  void report(Summary& summary, const BodyCoupling& body) const;

 private:
  std::filesystem::path output_;
  std::unique_ptr<io::CsvWriter> csv_;
  std::vector<double> t_;
  std::vector<motion::Vec6> eta_;
};

}  // namespace carena::flow
