// Grid-convergence study and numerical uncertainty by the procedure of Stern, Wilson, Coleman
// & Paterson (2001), "Comprehensive approach to verification and validation of CFD
// simulations - Part 1: Methodology and procedures", J. Fluids Eng. 123, 793-802, with the
// factor-of-safety form of Wilson, Stern et al. (2004) for the uncertainty
// (../shared/docs/conventions.md, "Verification and validation"). Three solutions S1 (fine),
// S2, S3 (coarse) at a constant refinement ratio r_G:
//   eps21 = S2 - S1, eps32 = S3 - S2, R_G = eps21 / eps32
//   0 < R_G < 1 (monotonic): p_G = ln(eps32 / eps21) / ln r_G, delta*_RE = eps21 / (r_G^p_G - 1),
//     C_G = (r_G^p_G - 1) / (r_G^p_th - 1),
//     U_G  = [9.6 (1 - C_G)^2 + 1.1] |delta*_RE| where |1 - C_G| < 0.125, else
//            [2 |1 - C_G| + 1] |delta*_RE|,
//     U_GC = [2.4 (1 - C_G)^2 + 0.1] |delta*_RE| where |1 - C_G| < 0.125, else
//            |1 - C_G| |delta*_RE|  (the uncertainty of the corrected S_C = S1 - delta*_RE)
//   -1 < R_G < 0 (oscillatory): U_G = (max S - min S) / 2
//   otherwise (divergent): no uncertainty can be estimated.
// Validation: E = D - S, U_V^2 = U_D^2 + U_SN^2 (U_SN the simulation's numerical uncertainty,
// U_G where the grid dominates it); validated at the level U_V when |E| < U_V.
#pragma once

#include <cmath>
#include <string>

namespace carena::analysis {

enum class GridConvergence { Monotonic, Oscillatory, Divergent, Converged };

std::string to_string(GridConvergence c);

struct GridUncertainty {
  GridConvergence convergence = GridConvergence::Divergent;
  double ratio = 0.0;                  ///< R_G
  double order = 0.0;                  ///< p_G (monotonic)
  double correction_factor = 0.0;      ///< C_G (monotonic)
  double error_estimate = 0.0;         ///< delta*_RE (monotonic): S1 minus the extrapolated value
  double uncertainty = 0.0;            ///< U_G (monotonic, oscillatory; 0 when converged)
  double corrected_uncertainty = 0.0;  ///< U_GC (monotonic)
  double corrected = 0.0;              ///< S_C = S1 - delta*_RE (monotonic; S1 otherwise)
  bool estimated() const { return convergence != GridConvergence::Divergent; }
};

/// The study of fine, medium and coarse solutions at refinement ratio r (> 1) against the
/// scheme's theoretical order p_th. Throws carena::Error for r <= 1, p_th <= 0 or a non-finite
/// solution. A fine pair that agrees exactly (eps21 = 0, R_G = 0) is Converged with U_G = 0;
/// eps32 = 0 with eps21 != 0 is Divergent.
GridUncertainty grid_uncertainty(double fine, double medium, double coarse, double ratio,
                                 double theoretical_order);

struct Validation {
  double error = 0.0;        ///< E = D - S
  double uncertainty = 0.0;  ///< U_V = sqrt(U_D^2 + U_SN^2)
  bool validated() const { return std::abs(error) < uncertainty; }
};

/// E and U_V for data D (with its uncertainty U_D) and a simulation S (with U_SN).
Validation validate(double data, double data_uncertainty, double simulation,
                    double simulation_uncertainty);

}  // namespace carena::analysis
