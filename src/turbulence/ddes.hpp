// Delayed detached-eddy simulation on Menter's SST model (Gritskevich, Garbaruk, Schuetze &
// Menter 2012, "Development of DDES and IDDES formulations for the k-omega shear stress
// transport model", Flow Turbul. Combust. 88, 431-449; the DDES shielding of Spalart et al.
// 2006, Theor. Comput. Fluid Dyn. 20, 181-195). The destruction term of k becomes
//   beta* k omega  ->  sqrt(k^3) / l_DDES,   l_DDES = l_RANS - f_d max(0, l_RANS - l_LES),
//   l_RANS = sqrt(k) / (beta* omega),  l_LES = C_DES h_max,  C_DES = 0.78 F1 + 0.61 (1 - F1),
//   f_d = 1 - tanh[(C_d1 r_d)^C_d2],  C_d1 = 20, C_d2 = 3,
//   r_d = (nu_t + nu) / (kappa^2 d^2 sqrt(0.5 (S^2 + Omega^2))).
// f_d is 0 in attached boundary layers (r_d = 1 in the log layer: shielded, RANS) and 1 away
// from walls, where the model is LES wherever the grid resolves below the RANS length scale.
// h_max at a point: the longest of its grid spacings |dx/dxi^d| (the edge vectors from the
// metrics; on a smooth grid the mean of the two edges along each line), over the directions
// that are not flat (a one-cell-thick 2D grid's span does not count).
#pragma once

#include <vector>

#include "turbulence/sst.hpp"

namespace carena::turbulence {

struct DdesConstants {
  double c_des1 = 0.78, c_des2 = 0.61;  ///< C_DES by F1 between the inner and outer sets
  double c_d1 = 20.0, c_d2 = 3.0;       ///< the shielding function's constants
};

/// DDES's part of the closure at one point.
struct DdesTerms {
  double r_d = 0.0, f_d = 0.0, l_rans = 0.0, l_les = 0.0, l_ddes = 0.0;
  double k_destruction = 0.0;  ///< the rate sqrt(k) / l_DDES (beta* omega where l_DDES = l_RANS)
};

class DdesModel : public SstModel {
 public:
  /// The DDES terms from the SST closure's values at a point with largest edge h_max.
  static DdesTerms blend(const SstConstants& c, const DdesConstants& d, const SstPoint& p,
                         const SstTerms& t, double h_max);

  DdesModel(flow::FlowSolver& flow, SstSettings settings, DdesConstants constants = {});

  /// f_d per stored point (0: shielded, RANS; 1: the LES branch is open).
  const std::vector<double>& shielding() const { return fd_; }
  /// l_DDES / l_RANS per stored point (1: RANS; below 1: LES).
  const std::vector<double>& length_ratio() const { return ratio_; }
  const std::vector<double>& largest_edge() const { return h_max_; }
  /// SST's fields, f_d and l_DDES / l_RANS.
  std::vector<Field> output_fields() const override;
  std::string state_text() const override;
  /// SST's figures and the share of the points where the LES branch acts.
  void report(Summary& summary) const override;

 protected:
  void modify(std::size_t q, const SstPoint& point, SstTerms& terms) override;

 private:
  DdesConstants constants_;
  std::vector<double> h_max_, fd_, ratio_;
};

}  // namespace carena::turbulence
