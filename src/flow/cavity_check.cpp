#include "flow/cavity_check.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/summary.hpp"
#include "io/csv_writer.hpp"

namespace carena::flow {

namespace {
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name, const std::filesystem::path& file) const {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return c;
    }
    throw Error(file.string() + ": no column '" + name + "'");
  }
};

Table read_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error("cannot read the cavity reference table " + file.string());
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.header.empty()) {
      t.header = cells;
      continue;
    }
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(std::stod(c));
    t.rows.push_back(row);
  }
  return t;
}

// Linear interpolation of f(s) given at increasing s.
double interpolate(const std::vector<double>& s, const std::vector<double>& f, double at) {
  const auto it = std::upper_bound(s.begin(), s.end(), at);
  if (it == s.begin()) return f.front();
  if (it == s.end()) return f.back();
  const auto i = static_cast<std::size_t>(it - s.begin());
  const double w = (at - s[i - 1]) / (s[i] - s[i - 1]);
  return (1.0 - w) * f[i - 1] + w * f[i];
}

// Values of component c along the line where coordinate `across` equals 0.5 (of the box),
// as a function of coordinate `along`, on the first plane of the third coordinate. The box's
// points form a tensor grid whatever its blocks: they are found by their coordinates.
void centreline(const FlowSolver& s, int c, int across, int along, std::vector<double>& pos,
                std::vector<double>& val) {
  const Layout& lay = s.layout();
  const auto& geo = s.geometry();
  const int normal = 3 - across - along;
  const auto key = [](double v) { return std::llround(v * 1e9); };
  long long plane = std::numeric_limits<long long>::max();
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (lay.owned(q)) plane = std::min(plane, key(geo.coord(normal)[q]));
  }
  plane = lay.min(static_cast<long>(plane));
  // (a, b, f) of every owned point on the plane, from every rank
  std::vector<double> mine;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (!lay.owned(q) || key(geo.coord(normal)[q]) != plane) continue;
    mine.insert(mine.end(), {geo.coord(across)[q], geo.coord(along)[q],
                             s.velocity()[static_cast<std::size_t>(c)][q]});
  }
  std::vector<double> all = mine;
  if (lay.ranks() > 1) {
    const int n = static_cast<int>(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(lay.ranks())), at(counts.size(), 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, lay.comm());
    for (std::size_t r = 1; r < counts.size(); ++r) at[r] = at[r - 1] + counts[r - 1];
    all.resize(static_cast<std::size_t>(at.back() + counts.back()));
    MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), at.data(), MPI_DOUBLE,
                   lay.comm());
  }
  std::map<long long, double> a_of, b_of;  // the tensor grid's coordinates
  std::map<std::pair<long long, long long>, double> f;
  for (std::size_t k = 0; k + 2 < all.size(); k += 3) {
    const double a = all[k], b = all[k + 1];
    a_of[key(a)] = a;
    b_of[key(b)] = b;
    f[{key(a), key(b)}] = all[k + 2];
  }
  std::vector<double> a;
  for (const auto& [k, v] : a_of) a.push_back(v);
  const double mid = 0.5 * (a.front() + a.back());
  pos.clear();
  val.clear();
  for (const auto& [kb, b] : b_of) {
    std::vector<double> line;
    for (const auto& [ka, av] : a_of) {
      const auto it = f.find({ka, kb});
      if (it == f.end()) throw Error("cavity check: the grid is not a tensor grid of points");
      line.push_back(it->second);
    }
    pos.push_back(b);
    val.push_back(interpolate(a, line, mid));
  }
}
}  // namespace

CavityCheckResult check_cavity(const FlowSolver& solver, const CavityCheckSpec& spec) {
  const Table t = read_table(spec.reference);
  const std::string re = std::to_string(spec.re);
  const auto cy = t.column("y", spec.reference), cu = t.column("u_re" + re, spec.reference);
  const auto cx = t.column("x", spec.reference), cv = t.column("v_re" + re, spec.reference);
  CavityCheckResult r;
  r.re = spec.re;
  r.tolerance = spec.tolerance;
  std::vector<double> pos, val;
  centreline(solver, 0, 0, 1, pos, val);
  for (const auto& row : t.rows) {
    r.y.push_back(row[cy]);
    r.u_ref.push_back(row[cu] * spec.lid_velocity);
    r.u.push_back(interpolate(pos, val, row[cy]));
    r.u_error = std::max(r.u_error, std::abs(r.u.back() - r.u_ref.back()) / spec.lid_velocity);
  }
  centreline(solver, 1, 1, 0, pos, val);
  for (const auto& row : t.rows) {
    r.x.push_back(row[cx]);
    r.v_ref.push_back(row[cv] * spec.lid_velocity);
    r.v.push_back(interpolate(pos, val, row[cx]));
    r.v_error = std::max(r.v_error, std::abs(r.v.back() - r.v_ref.back()) / spec.lid_velocity);
  }
  return r;
}

void CavityCheckResult::report(Summary& summary, const std::filesystem::path& folder) const {
  summary.set(
      "u_centreline_max_error", u_error, "-",
      "max |u - u_Ghia| / U_lid on x = 0.5 (Ghia et al. 1982, Re " + std::to_string(re) + ")");
  summary.set("v_centreline_max_error", v_error, "-",
              "max |v - v_Ghia| / U_lid on y = 0.5 (Ghia et al. 1982)");
  summary.set("u_centreline_min", *std::min_element(u.begin(), u.end()), "m/s",
              "minimum u on x = 0.5 at the tabulated points");
  summary.set_flag("ghia_within_tolerance", pass(),
                   "both centrelines within " + std::to_string(tolerance) + " U_lid");
  io::CsvWriter csv(
      folder / "centrelines.csv",
      {{"y", "m"}, {"u", "m/s"}, {"u Ghia", "m/s"}, {"x", "m"}, {"v", "m/s"}, {"v Ghia", "m/s"}});
  for (std::size_t i = 0; i < y.size(); ++i) csv.row({y[i], u[i], u_ref[i], x[i], v[i], v_ref[i]});
}

}  // namespace carena::flow
