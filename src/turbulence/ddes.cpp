#include "turbulence/ddes.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/summary.hpp"

namespace carena::turbulence {

DdesTerms DdesModel::blend(const SstConstants& c, const DdesConstants& d, const SstPoint& p,
                           const SstTerms& t, double h_max) {
  DdesTerms out;
  const double k = std::max(p.k, 0.0), w = p.omega, y = p.wall_distance;
  out.l_rans = std::sqrt(k) / (c.beta_star * w);
  out.l_les = (d.c_des1 * t.f1 + d.c_des2 * (1.0 - t.f1)) * h_max;
  const double rate = std::sqrt(0.5 * (t.strain * t.strain + t.vorticity * t.vorticity));
  // on a wall (d = 0) or where the flow does not deform (rate 0): r_d infinite, f_d = 0
  const double den = c.kappa * c.kappa * y * y * rate;
  out.r_d = den > 0.0 && std::isfinite(y) ? (t.nu_t + p.nu) / den
            : std::isfinite(y)            ? std::numeric_limits<double>::infinity()
                                          : 0.0;  // no wall at all: nothing to shield
  out.f_d = 1.0 - std::tanh(std::pow(d.c_d1 * out.r_d, d.c_d2));
  out.l_ddes = out.l_rans - out.f_d * std::max(0.0, out.l_rans - out.l_les);
  // sqrt(k^3) / l_DDES as a rate on k; where l_DDES = l_RANS it is SST's beta* omega exactly
  out.k_destruction =
      out.l_ddes < out.l_rans && out.l_ddes > 0.0 ? std::sqrt(k) / out.l_ddes : t.k_destruction;
  return out;
}

DdesModel::DdesModel(flow::FlowSolver& flow, SstSettings settings, DdesConstants constants)
    : SstModel(flow, std::move(settings)), constants_(constants) {
  const flow::Layout& lay = this->flow().layout();
  const flow::Geometry& geo = this->flow().geometry();
  h_max_.assign(lay.size(), 0.0);
  fd_.assign(lay.size(), 0.0);
  ratio_.assign(lay.size(), 1.0);
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (!lay.owned(q)) continue;
    // the grid's edge vectors dx/dxi^d, the columns of the inverse of (d xi^l / d x_c): the
    // local spacing along each index direction, across periodic seams as well
    const Eigen::Matrix3d edges = geo.cartesian_derivatives(q).inverse();
    const flow::Ijk p = lay.ijk(q);
    double h = 0.0;
    for (int d = 0; d < 3; ++d)
      if (!lay.flat(p.block, d)) h = std::max(h, edges.col(d).norm());
    h_max_[q] = h;
  }
  lay.exchange(h_max_);
  evaluate();  // the base's evaluation ran before h_max existed: DDES's terms from the start
  this->flow().set_eddy_viscosity(eddy_viscosity());
}

void DdesModel::modify(std::size_t q, const SstPoint& point, SstTerms& terms) {
  const DdesTerms d = blend(settings().constants, constants_, point, terms, h_max_[q]);
  fd_[q] = d.f_d;
  ratio_[q] = d.l_rans > 0.0 ? d.l_ddes / d.l_rans : 1.0;
  terms.k_destruction = d.k_destruction;
}

std::vector<flow::TurbulenceModel::Field> DdesModel::output_fields() const {
  auto out = SstModel::output_fields();
  out.push_back({"f_d", &fd_});
  out.push_back({"l_ddes_over_l_rans", &ratio_});
  return out;
}

std::string DdesModel::state_text() const {
  return SstModel::state_text() + fmt::format(" ddes {} {} {} {}", constants_.c_des1,
                                              constants_.c_des2, constants_.c_d1, constants_.c_d2);
}

void DdesModel::report(Summary& summary) const {
  SstModel::report(summary);
  const flow::Layout& lay = flow().layout();
  double les = 0.0, count = 0.0;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (!lay.owned(q)) continue;
    count += 1.0;
    les += ratio_[q] < 0.99 ? 1.0 : 0.0;
  }
  summary.set("les_fraction", lay.sum(les) / std::max(1.0, lay.sum(count)), "-",
              "DDES: share of the points where l_DDES < 0.99 l_RANS (the LES branch acts)");
}

namespace {

const bool registered = flow::TurbulenceRegistry::instance().add(
    "ddes", "delayed detached-eddy simulation on SST, Gritskevich et al. (docs/turbulence.md)",
    [](flow::FlowSolver& flow, const flow::TurbulenceSpec& spec) {
      return std::make_unique<DdesModel>(flow, SstSettings::from(spec));
    });

}  // namespace

}  // namespace carena::turbulence
