#include "flow/wall_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "io/csv_writer.hpp"
#include "io/plot.hpp"

namespace carena::flow {

double skin_friction(const WallSample& s, double q) {
  return std::copysign(s.shear.norm(), s.shear.x()) / q;
}

std::optional<std::pair<std::size_t, double>> wall_station(const std::vector<WallSample>& samples,
                                                           double xs) {
  for (std::size_t m = 0; m + 1 < samples.size(); ++m) {
    const WallSample &a = samples[m], &b = samples[m + 1];
    if (a.patch != b.patch) continue;
    const double lo = std::min(a.x.x(), b.x.x()), hi = std::max(a.x.x(), b.x.x());
    if (xs < lo || xs > hi || !(hi > lo)) continue;
    return std::make_pair(m, (xs - a.x.x()) / (b.x.x() - a.x.x()));
  }
  return std::nullopt;
}

void write_wall_distribution(const std::filesystem::path& folder,
                             const std::vector<WallSample>& samples, double q) {
  io::CsvWriter csv(folder / "wall_distribution.csv", {{"x", "m"},
                                                       {"y", "m"},
                                                       {"z", "m"},
                                                       {"Cp", "-"},
                                                       {"Cf", "-"},
                                                       {"tau_x", "Pa"},
                                                       {"tau_y", "Pa"},
                                                       {"tau_z", "Pa"}});
  io::Panel cp_panel, cf_panel;
  cp_panel.title = "Pressure coefficient";
  cf_panel.title = "Skin friction coefficient";
  cp_panel.xlabel = cf_panel.xlabel = "x [m]";
  cp_panel.ylabel = "Cp";
  cf_panel.ylabel = "Cf";
  std::string last;
  for (const WallSample& s : samples) {
    const double cf = skin_friction(s, q);
    csv.row({s.x.x(), s.x.y(), s.x.z(), s.p / q, cf, s.shear.x(), s.shear.y(), s.shear.z()});
    if (s.patch != last) {
      cp_panel.series.push_back({});
      cp_panel.series.back().label = s.patch;
      cf_panel.series.push_back(cp_panel.series.back());
      last = s.patch;
    }
    cp_panel.series.back().x.push_back(s.x.x());
    cp_panel.series.back().y.push_back(s.p / q);
    cf_panel.series.back().x.push_back(s.x.x());
    cf_panel.series.back().y.push_back(cf);
  }
  io::plot_png(folder / "wall_distribution.png", {cf_panel, cp_panel},
               "carena flow: wall distribution");
}

}  // namespace carena::flow
