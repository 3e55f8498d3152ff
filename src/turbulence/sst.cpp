#include "turbulence/sst.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/summary.hpp"
#include "flow/overset_rows.hpp"

namespace carena::turbulence {

SstSettings SstSettings::from(const flow::TurbulenceSpec& spec) {
  SstSettings s;
  s.intensity = spec.intensity;
  s.viscosity_ratio = spec.viscosity_ratio;
  s.freestream = spec.freestream;
  s.solver = spec.solver;
  s.scheme = spec.scheme;
  return s;
}

SstTerms SstModel::closure(const SstConstants& c, const SstPoint& p) {
  SstTerms t;
  const Eigen::Matrix3d s = 0.5 * (p.grad_u + p.grad_u.transpose());
  t.strain = std::sqrt(2.0 * s.cwiseProduct(s).sum());
  const Eigen::Matrix3d spin = 0.5 * (p.grad_u - p.grad_u.transpose());
  t.vorticity = std::sqrt(2.0 * spin.cwiseProduct(spin).sum());
  const double k = std::max(p.k, 0.0), w = p.omega, d = p.wall_distance;
  const double gkgw = p.grad_k.dot(p.grad_omega);
  if (!(d > 0.0)) {  // on the wall: the inner layer
    t.f1 = 1.0;
    t.f2 = 1.0;
  } else if (std::isfinite(d)) {
    const double cd = std::max(2.0 * c.sigma_w2 * gkgw / w, 1e-10);
    const double r = std::sqrt(k) / (c.beta_star * w * d);
    const double v = 500.0 * p.nu / (d * d * w);
    const double arg1 = std::min(std::max(r, v), 4.0 * c.sigma_w2 * k / (cd * d * d));
    const double arg2 = std::max(2.0 * r, v);
    t.f1 = std::tanh(std::pow(arg1, 4));
    t.f2 = std::tanh(arg2 * arg2);
  }  // no wall at all: both zero, the outer set
  const auto blend = [&t](double inner, double outer) {
    return t.f1 * inner + (1.0 - t.f1) * outer;
  };
  t.sigma_k = blend(c.sigma_k1, c.sigma_k2);
  t.sigma_w = blend(c.sigma_w1, c.sigma_w2);
  t.nu_t = c.a1 * k / std::max(c.a1 * w, t.strain * t.f2);
  t.k_production = std::min(t.nu_t * t.strain * t.strain, 10.0 * c.beta_star * k * w);
  t.k_destruction = c.beta_star * w;
  const double cross = 2.0 * (1.0 - t.f1) * c.sigma_w2 * gkgw / w;
  t.w_production = blend(c.alpha1, c.alpha2) * t.strain * t.strain + std::max(cross, 0.0);
  t.w_destruction = blend(c.beta1, c.beta2) * w + std::max(-cross, 0.0) / w;
  return t;
}

SstModel::SstModel(flow::FlowSolver& flow, SstSettings settings)
    : flow_(flow), settings_(std::move(settings)), distance_(flow.geometry(), flow.boundaries()) {
  const double nu = flow_.settings().nu;
  const double speed = settings_.freestream.norm();
  if (!(settings_.intensity > 0.0) || !(settings_.viscosity_ratio > 0.0) || !(speed > 0.0) ||
      !(nu > 0.0)) {
    throw Error(
        "SST: the free-stream turbulence needs a positive intensity, viscosity ratio, free-stream "
        "speed and viscosity (got " +
        std::to_string(settings_.intensity) + ", " + std::to_string(settings_.viscosity_ratio) +
        ", " + std::to_string(speed) + " m/s, " + std::to_string(nu) + " m^2/s)");
  }
  const double ui = settings_.intensity * speed;
  k_inf_ = 1.5 * ui * ui;
  w_inf_ = k_inf_ / (settings_.viscosity_ratio * nu);
  const flow::Layout& lay = flow_.layout();
  const std::size_t n = lay.size();
  w_wall_.assign(n, w_inf_);
  update_wall_omega();

  std::vector<flow::ScalarBoundary> kb, wb;
  for (const auto& bc : flow_.boundaries().conditions()) {
    flow::ScalarBoundary k, w;
    k.patch = w.patch = bc.patch;
    switch (bc.kind) {
      case grid::BoundaryKind::Wall:
        k.value = [](const Eigen::Vector3d&, double) { return 0.0; };
        w.field = &w_wall_;
        break;
      case grid::BoundaryKind::Inflow:
      case grid::BoundaryKind::FarField:
        k.kind = w.kind = flow::ScalarBoundary::Kind::Inflow;
        k.value = [v = k_inf_](const Eigen::Vector3d&, double) { return v; };
        w.value = [v = w_inf_](const Eigen::Vector3d&, double) { return v; };
        break;
      default: k.kind = w.kind = flow::ScalarBoundary::Kind::ZeroGradient; break;
    }
    kb.push_back(std::move(k));
    wb.push_back(std::move(w));
  }
  k_ = std::make_unique<flow::ScalarTransport>("k", flow_.geometry(), flow_.boundaries(), kb,
                                               settings_.solver);
  w_ = std::make_unique<flow::ScalarTransport>("omega", flow_.geometry(), flow_.boundaries(), wb,
                                               settings_.solver);
  // Overset holes: no turbulence, and an omega that keeps the closure finite
  w_->set_hole_value(w_inf_);
  for (auto* v : {&nu_t_, &f1_, &gamma_k_, &gamma_w_, &pk_, &dk_, &pw_, &dw_}) v->assign(n, 0.0);
  set([this](const Eigen::Vector3d&, double) { return k_inf_; },
      [this](const Eigen::Vector3d&, double) { return w_inf_; });
  flow_.stages().add("turbulence", [this] { solve(); });
  if (flow_.relative_motion()) {
    // Bodies moving relative to each other: k and omega carried onto every new connectivity
    // (the time levels BDF2 keeps), new patterns, the distance to the moved walls.
    flow_.carry_on_reassembly(&k_->value(), 0.0);
    flow_.carry_on_reassembly(&k_->previous(), 0.0);
    flow_.carry_on_reassembly(&w_->value(), w_inf_);
    flow_.carry_on_reassembly(&w_->previous(), w_inf_);
    flow_.after_reassembly([this] {
      k_->reset_solver();
      w_->reset_solver();
      distance_.update();
      update_wall_omega();
      // the eddy viscosity of the new receptors for the step's first momentum solve
      evaluate();
      flow_.set_eddy_viscosity(nu_t_);
    });
  }
}

void SstModel::update_wall_omega() {
  // omega at a wall point from the wall distance of the interior point next to it (Menter
  // 1994: 10 times the near-wall solution 6 nu / (beta1 y^2) at y = d1). That point is one step
  // inward in every direction in which the wall point lies on the edge of the domain: the
  // normal neighbour on a face, the diagonal one at an edge or a corner (whose normal neighbour
  // lies on the other wall, at distance 0).
  const flow::Layout& lay = flow_.layout();
  const double nu = flow_.settings().nu;
  for (const auto& bp : flow_.boundaries().points()) {
    const auto& bc = flow_.boundaries().conditions()[static_cast<std::size_t>(bp.condition)];
    if (bc.kind != grid::BoundaryKind::Wall) continue;
    const flow::Ijk p = lay.ijk(bp.node);
    std::array<int, 3> in{0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      if (lay.neighbour(p, d, -1) < 0 && lay.neighbour(p, d, 1) >= 0)
        in[static_cast<std::size_t>(d)] = 1;
      if (lay.neighbour(p, d, 1) < 0 && lay.neighbour(p, d, -1) >= 0)
        in[static_cast<std::size_t>(d)] = -1;
    }
    const long n1 = lay.offset(p, in);
    if (n1 < 0) continue;
    const double d1 = distance_.distance()[static_cast<std::size_t>(n1)];
    if (d1 > 0.0) w_wall_[bp.node] = 60.0 * nu / (settings_.constants.beta1 * d1 * d1);
  }
  lay.exchange(w_wall_);
}

void SstModel::set(const flow::ScalarFunction& k, const flow::ScalarFunction& omega) {
  k_->set(k, flow_.time());
  w_->set(omega, flow_.time());
  const flow::Layout& lay = flow_.layout();
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (lay.empty(q)) continue;
    if (!(k_->value()[q] >= 0.0) || !(w_->value()[q] > 0.0)) {
      throw Error("SST: the initial k must be >= 0 and omega > 0 everywhere; at (" +
                  std::to_string(flow_.geometry().point(q).x()) + ", " +
                  std::to_string(flow_.geometry().point(q).y()) + ", " +
                  std::to_string(flow_.geometry().point(q).z()) + ") k = " +
                  std::to_string(k_->value()[q]) + ", omega = " + std::to_string(w_->value()[q]));
    }
  }
  evaluate();
  flow_.set_eddy_viscosity(nu_t_);
}

void SstModel::modify(std::size_t, const SstPoint&, SstTerms&) {}

void SstModel::evaluate() {
  const flow::Geometry& geo = flow_.geometry();
  const flow::Layout& lay = flow_.layout();
  const std::size_t n = lay.size();
  const double nu = flow_.settings().nu;
  // index differences D_l of the velocity components, k and omega
  std::array<std::array<std::vector<double>, 3>, 5> diff;
  const std::array<const std::vector<double>*, 5> fields{
      &flow_.velocity()[0], &flow_.velocity()[1], &flow_.velocity()[2], &k_->value(), &w_->value()};
  for (std::size_t f = 0; f < fields.size(); ++f) {
    for (int l = 0; l < 3; ++l)
      diff[f][static_cast<std::size_t>(l)] = geo.difference(*fields[f], l);
  }
  for (std::size_t q = 0; q < n; ++q) {
    if (lay.empty(q)) continue;
    const Eigen::Matrix3d binv = geo.cartesian_derivatives(q);
    const auto grad = [&](std::size_t f) {
      const Eigen::Vector3d dl(diff[f][0][q], diff[f][1][q], diff[f][2][q]);
      return Eigen::Vector3d(binv.transpose() * dl);
    };
    SstPoint p;
    p.k = k_->value()[q];
    p.omega = w_->value()[q];
    p.nu = nu;
    p.wall_distance = distance_.distance()[q];
    for (std::size_t i = 0; i < 3; ++i) p.grad_u.row(static_cast<int>(i)) = grad(i).transpose();
    p.grad_k = grad(3);
    p.grad_omega = grad(4);
    SstTerms t = closure(settings_.constants, p);
    modify(q, p, t);
    nu_t_[q] = t.nu_t;
    f1_[q] = t.f1;
    gamma_k_[q] = nu + t.sigma_k * t.nu_t;
    gamma_w_[q] = nu + t.sigma_w * t.nu_t;
    pk_[q] = t.k_production;
    dk_[q] = t.k_destruction;
    pw_[q] = t.w_production;
    dw_[q] = t.w_destruction;
  }
  // Overset grids: the receptors' eddy viscosity and the diffusivities of k and omega from
  // their donors (their own velocity gradients reach across the fringe into holes), none in
  // holes.
  if (const flow::OversetRows* overset = flow_.boundaries().overset(); overset && overset->any()) {
    for (auto* f : {&nu_t_, &gamma_k_, &gamma_w_}) lay.exchange(*f);  // the donors' copies
    overset->interpolate(nu_t_, 0.0);
    overset->interpolate(gamma_k_, nu);
    overset->interpolate(gamma_w_, nu);
    lay.exchange(gamma_k_);
    lay.exchange(gamma_w_);
  }
  lay.exchange(nu_t_);
}

double SstModel::relative_residual(const flow::ScalarTransport& eq, double& first) const {
  // as the flow's momentum residual: relative to the step's first outer iteration, and zero
  // below what the linear solver's own tolerance leaves of the right-hand side
  const double floor = std::max(1e-12, settings_.solver.rtol) * eq.rhs_norm();
  const double r = eq.start_residual();
  if (new_step_) first = r;
  return r <= floor ? 0.0 : r / std::max(first, floor);
}

void SstModel::solve() {
  new_step_ = flow_.steps() != last_step_;
  if (new_step_) {  // the first outer iteration of a step
    k_->advance();
    w_->advance();
    last_step_ = flow_.steps();
  }
  const flow::MomentumInputs& in = flow_.step_inputs();
  evaluate();
  flow::ScalarStep step;
  step.dt = in.dt;
  step.bdf = in.bdf;
  step.time = in.time;
  step.contravariant = in.contravariant;
  step.scheme = settings_.scheme;
  step.positive = true;
  // the two equations with the same closure terms, then the eddy viscosity from both
  step.diffusivity = &gamma_k_;
  step.production = &pk_;
  step.destruction = &dk_;
  const flow::Layout& lay = flow_.layout();
  std::vector<char> clipped(lay.size(), 0);  // owned points whose k or omega was clipped
  k_->solve(step);
  const double rk = relative_residual(*k_, first_k_);
  for (std::size_t q = 0; q < lay.size(); ++q) {
    double& v = k_->value()[q];
    if (v < 0.0) {
      v = 0.0;
      clipped[q] = 1;
    }
  }
  step.diffusivity = &gamma_w_;
  step.production = &pw_;
  step.destruction = &dw_;
  w_->solve(step);
  flow_.report_residual(std::max(rk, relative_residual(*w_, first_w_)));
  const double floor = 1e-10 * w_inf_;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    double& v = w_->value()[q];
    if (v < floor) {
      v = floor;
      clipped[q] = 1;
    }
  }
  // Overset holes (and orphans without a donor) hold k = 0 and omega = its free-stream value by
  // their rows; exactly so, and not counted as clipped.
  if (const flow::OversetRows* overset = flow_.boundaries().overset(); overset && overset->any()) {
    for (std::size_t q = 0; q < lay.size(); ++q) {
      if (!overset->frozen(q)) continue;
      k_->value()[q] = 0.0;
      w_->value()[q] = w_inf_;
      clipped[q] = 0;
    }
  }
  double count = 0.0;
  for (std::size_t q = 0; q < lay.size(); ++q) count += lay.owned(q) && clipped[q] ? 1.0 : 0.0;
  clipped_ = static_cast<long>(lay.sum(count));
  evaluate();
  flow_.set_eddy_viscosity(nu_t_);
}

std::vector<flow::TurbulenceModel::Field> SstModel::output_fields() const {
  return {{"k", &k_->value()},
          {"omega", &w_->value()},
          {"nu_t", &nu_t_},
          {"wall_distance", &distance_.distance()},
          {"F1", &f1_}};
}

void SstModel::save(io::Checkpoint& ck) const {
  const std::size_t n = flow_.layout().size();
  ck.put("turbulence/k", {n}, k_->value());
  ck.put("turbulence/k_previous", {n}, k_->previous());
  ck.put("turbulence/omega", {n}, w_->value());
  ck.put("turbulence/omega_previous", {n}, w_->previous());
}

void SstModel::restore(const io::Checkpoint& ck) {
  const std::size_t n = flow_.layout().size();
  k_->value() = ck.reals("turbulence/k", {n});
  k_->previous() = ck.reals("turbulence/k_previous", {n});
  w_->value() = ck.reals("turbulence/omega", {n});
  w_->previous() = ck.reals("turbulence/omega_previous", {n});
  last_step_ = -1;  // the next solve starts a step
  evaluate();
  flow_.set_eddy_viscosity(nu_t_);
}

std::string SstModel::state_text() const {
  const SstConstants& c = settings_.constants;
  return fmt::format(
      "sst a1 {} beta* {} kappa {} set1 {} {} {} {} set2 {} {} {} {} Tu {} ratio {} U {} {} {} "
      "scheme {}",
      c.a1, c.beta_star, c.kappa, c.alpha1, c.beta1, c.sigma_k1, c.sigma_w1, c.alpha2, c.beta2,
      c.sigma_k2, c.sigma_w2, settings_.intensity, settings_.viscosity_ratio,
      settings_.freestream.x(), settings_.freestream.y(), settings_.freestream.z(),
      static_cast<int>(settings_.scheme));
}

void SstModel::report(Summary& summary) const {
  const flow::Layout& lay = flow_.layout();
  double ratio = 0.0;
  for (std::size_t q = 0; q < lay.size(); ++q)
    if (lay.owned(q)) ratio = std::max(ratio, nu_t_[q] / flow_.settings().nu);
  ratio = lay.max(ratio);
  summary.set("freestream_k", k_inf_, "m^2/s^2", "SST: free-stream k, 1.5 (Tu U)^2");
  summary.set("freestream_omega", w_inf_, "1/s", "SST: free-stream omega, k / (nu ratio)");
  summary.set("max_eddy_viscosity_ratio", ratio, "-", "SST: the largest nu_t / nu at the end");
  summary.set("clipped_points", static_cast<double>(clipped_), "-",
              "SST: points whose k or omega the last solve left below its floor");
}

namespace {

const bool registered = flow::TurbulenceRegistry::instance().add(
    "sst", "Menter SST k-omega, 2003 form (docs/turbulence.md)",
    [](flow::FlowSolver& flow, const flow::TurbulenceSpec& spec) {
      return std::make_unique<SstModel>(flow, SstSettings::from(spec));
    });

}  // namespace

}  // namespace carena::turbulence
