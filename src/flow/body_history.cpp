#include "flow/body_history.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "io/plot.hpp"

namespace carena::flow {

namespace {
const char* const dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
}

BodyHistory::BodyHistory(const std::filesystem::path& output, bool writer, bool resume)
    : output_(output) {
  if (!writer) return;
  const std::filesystem::path file = output / "bodies.csv";
  if (resume && std::filesystem::exists(file)) {
    // the rows the resumed run keeps (cut back to the checkpoint's step by the job)
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string cell;
      std::vector<double> v;
      while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
      if (v.size() < 8) continue;
      t_.push_back(v[1]);
      motion::Vec6 eta;
      for (int i = 0; i < 6; ++i) eta[i] = v[2 + static_cast<std::size_t>(i)];
      eta_.push_back(eta);
    }
  }
  std::vector<io::CsvWriter::Column> cols{{"step", "-"}, {"t", "s"}};
  for (const char* c : {"x", "y", "z"}) cols.push_back({fmt::format("eta {}", c), "m"});
  for (const char* c : {"phi", "theta", "psi"}) cols.push_back({fmt::format("eta {}", c), "rad"});
  for (const char* c : {"u", "v", "w"}) cols.push_back({fmt::format("nu {}", c), "m/s"});
  for (const char* c : {"p", "q", "r"}) cols.push_back({fmt::format("nu {}", c), "rad/s"});
  for (const char* c : {"x", "y", "z"}) cols.push_back({fmt::format("fluid F{}", c), "N"});
  for (const char* c : {"x", "y", "z"}) cols.push_back({fmt::format("fluid M{}", c), "N m"});
  csv_ = std::make_unique<io::CsvWriter>(file, cols, resume);
}

void BodyHistory::row(long step, double t, const BodyCoupling& body) {
  if (!csv_) return;
  const motion::BodyState& s = body.state();
  std::vector<double> r{static_cast<double>(step), t};
  r.insert(r.end(), s.eta.data(), s.eta.data() + 6);
  r.insert(r.end(), s.nu.data(), s.nu.data() + 6);
  const Eigen::Vector3d f = body.fluid_loads().force(), m = body.fluid_loads().moment();
  r.insert(r.end(), f.data(), f.data() + 3);
  r.insert(r.end(), m.data(), m.data() + 3);
  csv_->row(r);
  t_.push_back(t);
  eta_.push_back(s.eta);
}

void BodyHistory::report(Summary& summary, const BodyCoupling& body) const {
  if (!csv_) return;
  const auto& free = body.system().body(0).free();
  io::Panel panel;
  panel.title = fmt::format("Body '{}'", body.spec().name);
  panel.xlabel = "t [s]";
  panel.ylabel = "displacement [m], angle [rad]";
  for (int i = 0; i < 6; ++i) {
    if (!free[static_cast<std::size_t>(i)]) continue;
    double largest = 0.0;
    io::Series s;
    s.label = dof_names[i];
    for (std::size_t n = 0; n < eta_.size(); ++n) {
      largest = std::max(largest, std::abs(eta_[n][i]));
      s.x.push_back(t_[n]);
      s.y.push_back(eta_[n][i]);
    }
    const char* unit = i < 3 ? "m" : "rad";
    summary.set(fmt::format("body_{}_max", dof_names[i]), largest, unit,
                "largest |eta| of the body's free degree of freedom over the run");
    summary.set(fmt::format("body_{}_last", dof_names[i]), body.state().eta[i], unit,
                "eta of the body's free degree of freedom at the end");
    panel.series.push_back(std::move(s));
  }
  io::plot_png(output_ / "bodies.png", {panel}, "carena flow: body motion");
}

}  // namespace carena::flow
