// PISO-type pressure correctors (Issa 1986, J. Comput. Phys. 62, 40-65; docs/numerics.md,
// "Pressure-velocity coupling"). With the momentum rows A u = b - G p and u* the velocity of
// the momentum solve (A u* = b - G p up to its own residual), corrections u += c_k, c_k = -a G p'_k
// at the interior points, p += p'_k, and Jacobi steps in between leave at the interior points
// the momentum residual
//   R = A u - b + G p = A (u - u*) + G sum_k p'_k = A (u - u*) - C / a,   C = sum_k c_k,
// which after the first correction alone is A c_1 - c_1 / a: for a = dt/g0 the neighbour terms
// L c_1 of the move (A = (g0/dt) I + L; convection and diffusion). Each later corrector moves
// the interior velocity by -D^-1 R, D the rows' diagonal (Issa's A_P: one Jacobi step on the
// momentum equations from the corrected fields), and corrects again. Dividing by the time term
// alone, g0/dt, would be explicit in the diffusion: unstable where dt nu / h^2 is large (the
// cylinder's wall cells diverged in the first step).
#include <cstddef>
#include <vector>

#include "flow/flow_solver.hpp"

namespace carena::flow {

void FlowSolver::neighbour_predictor(double a) {
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  std::vector<double> du(n), adu, diagonal(n, 0.0);
  for (std::size_t q = 0; q < n; ++q) {
    if (lay.owned(q) && bcs_.solved(q)) diagonal[q] = rows_.diagonal(q);
  }
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t q = 0; q < n; ++q) du[q] = u_[c][q] - piso_start_[c][q];
    // over several ranks the overset rows' remote donors follow the stored points
    rows_.multiply(overset_.columns_of(du, extended_), adu);
    // Interior points only: their rows are the same for the three components (a symmetry
    // plane's rows, which differ, are boundary rows). Boundary points are left as they are (the
    // outflow balance and the next correction move the extrapolated ones); receptors follow
    // their donors.
    for (std::size_t q = 0; q < n; ++q) {
      if (lay.owned(q) && bcs_.solved(q))
        u_[c][q] -= (adu[q] - piso_moved_[c][q] / a) / diagonal[q];
    }
    lay.exchange(u_[c]);
    if (bcs_.overset() != nullptr) {
      bcs_.overset()->interpolate(u_[c], 0.0);
      lay.exchange(u_[c]);
    }
  }
}

}  // namespace carena::flow
