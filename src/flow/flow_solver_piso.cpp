// PISO-type pressure correctors (Issa 1986, J. Comput. Phys. 62, 40-65; docs/numerics.md,
// "Pressure-velocity coupling"). With the momentum rows A u = b - G p, the correction
// u** = u* - a G p' leaves the momentum residual
//   R = A u** - b + G p** = (A u* - b + G p) + A du + G p' = A du - du / a,   du = u** - u*,
// up to the momentum solve's own residual: for a = dt/g0 the neighbour terms L du of the move
// (A = (g0/dt) I + L; convection and diffusion). The next corrector moves the velocity by
// -D^-1 R, D the rows' diagonal (Issa's A_P: one Jacobi step on the momentum equations from
// u**, p**), and corrects again. Dividing by the time term alone, g0/dt, would be explicit in
// the diffusion: unstable where dt nu / h^2 is large (the cylinder's wall cells diverged).
#include <cstddef>
#include <vector>

#include "flow/flow_solver.hpp"

namespace carena::flow {

void FlowSolver::neighbour_predictor(double a) {
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  std::vector<double> du(n), adu;
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t q = 0; q < n; ++q) du[q] = u_[c][q] - piso_before_[c][q];
    // over several ranks the overset rows' remote donors follow the stored points
    rows_.multiply(overset_.columns_of(du, extended_), adu);
    // Interior points only: their rows are the same for the three components (a symmetry
    // plane's rows, which differ, are boundary rows). Boundary points keep their values until
    // the next correction and momentum solve; receptors follow their donors.
    for (std::size_t q = 0; q < n; ++q) {
      if (lay.owned(q) && bcs_.solved(q)) u_[c][q] -= (adu[q] - du[q] / a) / rows_.diagonal(q);
    }
    lay.exchange(u_[c]);
    if (bcs_.overset() != nullptr) {
      bcs_.overset()->interpolate(u_[c], 0.0);
      lay.exchange(u_[c]);
    }
  }
}

}  // namespace carena::flow
