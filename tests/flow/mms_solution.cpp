#include "mms_solution.hpp"

#include <cmath>
#include <numbers>

namespace carena::flow::test {

namespace {
double f(double t) {
  return 1.0 + 0.5 * std::sin(2.0 * t);
}
double fdot(double t) {
  return std::cos(2.0 * t);
}
// Spatial part phi, its gradient G(i, j) = d phi_i / d x_j.
void phi(const Manufactured& m, const Eigen::Vector3d& x, Eigen::Vector3d& v, Eigen::Matrix3d& g) {
  const double X = m.k[0] * x[0] + 0.3, Y = m.k[1] * x[1] + 0.2, Z = m.k[2] * x[2] + 0.1;
  const double sx = std::sin(X), cx = std::cos(X), sy = std::sin(Y), cy = std::cos(Y);
  const double sz = std::sin(Z), cz = std::cos(Z);
  const auto& a = m.amp;
  v = {a[0] * sx * cy * cz, a[1] * cx * sy * cz, a[2] * cx * cy * sz};
  g << a[0] * cx * cy * cz, -a[0] * sx * sy * cz, -a[0] * sx * cy * sz,  //
      -a[1] * sx * sy * cz, a[1] * cx * cy * cz, -a[1] * cx * sy * sz,   //
      -a[2] * sx * cy * sz, -a[2] * cx * sy * sz, a[2] * cx * cy * cz;
  g = g * m.k.asDiagonal();  // column j times k_j
}
}  // namespace

Eigen::Vector3d Manufactured::velocity(const Eigen::Vector3d& x, double t) const {
  Eigen::Vector3d v;
  Eigen::Matrix3d g;
  phi(*this, x, v, g);
  return stream + f(t) * v;
}

Eigen::Matrix3d Manufactured::velocity_gradient(const Eigen::Vector3d& x, double t) const {
  Eigen::Vector3d v;
  Eigen::Matrix3d g;
  phi(*this, x, v, g);
  return f(t) * g;
}

double Manufactured::pressure(const Eigen::Vector3d& x, double t) const {
  return f(t) * 0.5 * std::sin(k[0] * x[0] + 0.3) * std::cos(k[1] * x[1] + 0.2) *
         std::sin(k[2] * x[2] + 0.1);
}

Eigen::Vector3d Manufactured::pressure_gradient(const Eigen::Vector3d& x, double t) const {
  const double X = k[0] * x[0] + 0.3, Y = k[1] * x[1] + 0.2, Z = k[2] * x[2] + 0.1;
  return 0.5 * f(t) *
         Eigen::Vector3d(k[0] * std::cos(X) * std::cos(Y) * std::sin(Z),
                         -k[1] * std::sin(X) * std::sin(Y) * std::sin(Z),
                         k[2] * std::sin(X) * std::cos(Y) * std::cos(Z));
}

Eigen::Vector3d Manufactured::source(const Eigen::Vector3d& x, double t) const {
  Eigen::Vector3d v;
  Eigen::Matrix3d g;
  phi(*this, x, v, g);
  const Eigen::Vector3d gp = pressure_gradient(x, t);
  // (u . grad) u = f g (U + f phi); lap phi = -|k|^2 phi
  return fdot(t) * v + f(t) * (g * (stream + f(t) * v)) + nu * k.squaredNorm() * f(t) * v + gp;
}

grid::Block mapped_cube(const std::string& name, int n,
                        const std::function<Eigen::Vector3d(double, double, double)>& map) {
  grid::Block b(name, n, n, n);
  const auto at = [n](int m) { return static_cast<double>(m) / (n - 1); };
  for (int kk = 0; kk < n; ++kk) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) b.set_point(i, j, kk, map(at(i), at(j), at(kk)));
    }
  }
  return b;
}

grid::Block skewed_cube(int n) {
  const double pi = std::numbers::pi;
  grid::Block b = mapped_cube("cube", n, [pi](double xi, double eta, double zeta) {
    const double sx = (std::exp(1.2 * xi) - 1.0) / (std::exp(1.2) - 1.0);
    const double sy = (std::exp(0.8 * eta) - 1.0) / (std::exp(0.8) - 1.0);
    return Eigen::Vector3d(sx + 0.06 * std::sin(pi * eta) * std::sin(pi * zeta) + 0.1 * sy,
                           sy + 0.06 * std::sin(pi * xi) * std::sin(pi * zeta),
                           zeta + 0.05 * std::sin(pi * xi) * std::sin(pi * eta) + 0.1 * sx);
  });
  for (int face = 0; face < 6; ++face) {
    b.set_face(static_cast<grid::Face>(face), grid::BoundaryKind::Wall, "mms");
  }
  return b;
}

std::array<std::vector<double>, 3> contravariant(const Geometry& geometry, const Manufactured& m,
                                                 double t) {
  const std::size_t n = geometry.layout().size();
  std::array<std::vector<double>, 3> out;
  for (auto& c : out) c.assign(n, 0.0);
  for (std::size_t q = 0; q < n; ++q) {
    const Eigen::Vector3d u = m.velocity(geometry.point(q), t);
    for (int j = 0; j < 3; ++j) {
      const double bu =
          geometry.b(j, 0)[q] * u[0] + geometry.b(j, 1)[q] * u[1] + geometry.b(j, 2)[q] * u[2];
      out[static_cast<std::size_t>(j)][q] = bu / geometry.jacobian()[q];
    }
  }
  return out;
}

}  // namespace carena::flow::test
