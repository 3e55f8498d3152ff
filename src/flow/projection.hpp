// Pressure-velocity coupling by projection on the collocated nodes (docs/numerics.md). Each outer
// iteration: the momentum predictor u* (with the current pressure) is made divergence-free
// through a pressure correction p' solving
//   sum_d [a G'_d]_{face+} - [a G'_d]_{face-} = sum_d U*_{d,face+} - U*_{d,face-},
// a = dt/g0, G'_d = g^{dl} dp'/dxi^l on the faces (compact in the normal direction). The face
// fluxes U* carry a Rhie & Chow (1983, AIAA J. 21(11) 1525-1532) type momentum interpolation
// term a [avg(G_d) - G_d,face] of the current pressure, which removes the odd-even decoupling of
// collocated grids. Then u -= a (1/J) b^l_c dp'/dxi^l (nodal, central) and p += p' (scaled
// down in a conservative overset run's steps where dt/g0 exceeds a: project()).
// Open boundaries (extrapolated velocity, imposed pressure) take part in the momentum
// interpolation with the boundary point's gradient extrapolated as its velocity is, so that the
// face flux responds to p' exactly as the correction assumes; their velocities follow the
// corrected interior. See face_kind() for every boundary face.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "flow/boundary.hpp"
#include "flow/geometry.hpp"
#include "flow/linear_solver.hpp"
#include "flow/sparse_rows.hpp"

namespace carena::flow {

/// The mass balance of the overset grids' inner fringes (docs/overset.md), summed over the
/// regions they enclose: each region's net outward flux through the faces between a grid's
/// active points and the region's inner receptors (around holes and better grids' regions,
/// which enclose no source).
struct FringeBalance {
  double net = 0.0;          ///< sum over regions of |net flux|, as the continuity equations see it
  double uncorrected = 0.0;  ///< the same before the conservative correction (= net without it)
  double through = 0.0;      ///< through-flow: half the sum of the faces' absolute fluxes
  /// net / through (0 without inner fringes).
  double relative() const { return through > 0.0 ? net / through : 0.0; }
  double relative_uncorrected() const { return through > 0.0 ? uncorrected / through : 0.0; }
};

/// Under-relaxation of the conservative coupling's closed-face fluxes over a step's outer
/// iterations (OversetSettings::fringe_relaxation): the caller keeps it, clears it at the step's
/// first iteration and hands it to the divergence of each iteration's correction.
struct FringeRelaxation {
  double factor = 1.0;
  std::vector<std::size_t> faces;  ///< the closed faces (6 point + 2 direction + side), loop order
  std::vector<double> previous;    ///< their relaxed fluxes of the last iteration (before the
                                   ///< per-region correction)
  /// The last call's change sqrt(sum (F~_k - F_(k-1))^2) and size sqrt(sum F_(k-1)^2) over the
  /// faces it held (every rank): their ratio is the outer iterations' lag residual.
  double change = 0.0;
  double size = 0.0;
  /// Forgets the faces and fluxes (the step's first outer iteration).
  void clear() {
    faces.clear();
    previous.clear();
    change = size = 0.0;
  }
};

class Projection {
 public:
  /// `conservative`: the overset inner fringe faces carry fixed, mass-balanced fluxes
  /// (OversetSettings::conservative). `full_system`: keep the boundary points' rows in the p'
  /// system (eliminate_boundary_rows not applied; the same correction, for comparison).
  Projection(const Geometry& geometry, const BoundaryMap& boundaries, LinearSolverSettings settings,
             bool conservative = false, bool full_system = false);

  /// Continuity residual sum_d (U_face+ - U_face-) at every interior point (0 elsewhere), with the
  /// momentum-interpolated face fluxes of (u, p) and factor a; the overset fringes' mass balance
  /// into `balance` when given. `relax`: the conservative coupling's closed faces take
  /// previous + factor (flux - previous) where it holds their last fluxes, and it keeps the new
  /// ones (from the first face that is not the one held at its place on, unrelaxed).
  std::vector<double> divergence(const std::array<std::vector<double>, 3>& u,
                                 const std::vector<double>& p, double a,
                                 FringeBalance* balance = nullptr,
                                 FringeRelaxation* relax = nullptr) const;
  /// Where no boundary fixes the pressure and some extrapolated points have a zero-gradient
  /// pressure (an outflow in the sense of Ferziger & Peric 2002, 8.10), the continuity equations
  /// are only compatible when the boundary fluxes balance: adds one normal velocity delta to
  /// those points so that they do, and returns delta (0 otherwise).
  double balance_outflow(std::array<std::vector<double>, 3>& u, const std::vector<double>& p,
                         double a) const;
  /// Solves for p' and corrects u and p in place; returns the linear solve's result.
  /// `g0_over_dt` (BDF coefficient over the step) sets how convective outflow points respond;
  /// `div` is divergence(u, p, a) when the caller has it already (computed here when empty).
  /// `intermediate`: a later outer iteration supersedes this correction (its linear solve may stop
  /// at the pressure solver's rtol_intermediate).
  LinearSolveResult project(std::array<std::vector<double>, 3>& u, std::vector<double>& p, double a,
                            double time, double g0_over_dt, std::vector<double> div = {},
                            bool intermediate = false);
  /// Sets boundary pressures from their conditions: the Dirichlet value, or the value that gives
  /// the Neumann condition's normal derivative, sum_l g^{dl} D_l p = -s |b^d| dp/dn with D_d
  /// second-order one-sided inward and the tangential D_l along the boundary (central, one-sided
  /// where the block ends); on a grid orthogonal at the boundary only D_d remains.
  void apply_pressure_boundaries(std::vector<double>& p, double time) const;
  /// Builds the matrix again (overset rows that changed with a moving body).
  void rebuild() {
    solver_.reset();
    label_fringe_regions();
    build_matrix();
  }
  /// The closed surfaces the inner fringes form (fringe balance, conservative correction).
  int fringe_regions() const { return regions_; }
  /// The last correction p'.
  const std::vector<double>& correction() const { return dp_; }
  /// The pressure-correction solver (its counts of unconverged and broken-down solves).
  const LinearSolver& solver() const { return solver_; }

 private:
  /// The regions enclosed by inner fringes: each 6-connected set of a grid's inner receptors and
  /// holes, across its blocks and ranks, is one (around one body, or one better grid's region),
  /// and the faces between it and the grid's active points form one closed surface, which
  /// carries no net flux by itself. region_[q]: the region of an inner receptor q (owned or a
  /// copy), numbered alike on every rank; -1 elsewhere. Collective.
  void label_fringe_regions();
  std::vector<int> region_;
  int regions_ = 0;
  /// How the face between an interior point and its neighbour m carries flux: Interior (momentum
  /// interpolation), Fixed (m's velocity through the face metrics plus, where m imposes it, the
  /// half_face_shift; untouched by the correction: imposed velocity or Neumann pressure),
  /// FixedDirichlet (imposed velocity, imposed pressure: momentum interpolation with m's
  /// one-sided nodal gradient) or Open (extrapolated velocity, imposed pressure: momentum
  /// interpolation with m's gradient extrapolated as its velocity is).
  /// Fringe: an overset inner fringe receptor in conservative mode (the interior face's flux
  /// plus its enclosed region's mass-balance correction; closed to p', as in Tang, Jones &
  /// Sotiropoulos 2003, J. Comput. Phys. 191, 567-600).
  enum class Face { Interior, Fixed, FixedDirichlet, Open, Fringe };
  Face face_kind(std::size_t m) const;
  /// (1/J) b^l dp/dxi^l at an interior point (central), zero at boundary points (never corrected).
  Eigen::Vector3d nodal_gradient(const std::vector<double>& p, std::size_t r) const;
  /// Per direction, a value per stored point (the central differences
  /// 0.5 (p(+e_l) - p(-e_l)), zero where a side is missing, and the other work arrays).
  using Differences = std::array<std::vector<double>, 3>;
  /// One pass over the stored points for divergence(): the central differences of p into
  /// central_, the nodal fluxes U^d = b^d . u into flux_at_ and the nodal gradients
  /// G_d = g^{dl} D_l p (zero at boundary points and holes) into grad_at_.
  void nodal_terms(const std::array<std::vector<double>, 3>& u, const std::vector<double>& p) const;
  /// The compact gradient g^{dl} dp/dxi^l on the face between q and m = q + s e_d of layout
  /// block `block` (tangential parts from the central differences).
  double face_gradient(const std::vector<double>& p, const Differences& central, int block,
                       std::size_t q, std::size_t m, int d, int s) const;
  /// D_l p at point m: central, second-order one-sided where the block ends in l (zero in a flat
  /// direction, or with a single point in l).
  double difference(const std::vector<double>& p, std::size_t m, int l) const;
  /// g^{dl} dp/dxi^l at boundary point m: central along the boundary, second-order one-sided
  /// where the block ends.
  double boundary_gradient(const std::vector<double>& p, std::size_t m, int d) const;
  /// b^d(m) . (w1 grad p(n1) + w2 grad p(n2)) at an open boundary point m.
  double extrapolated_gradient(const std::vector<double>& p, std::size_t m, int d) const;
  void build_matrix();
  /// Takes the boundary points' rows out of the coupled system (build_matrix ends with it): a
  /// Neumann point's row p'_b = p'_n (n its inward neighbour) and a Dirichlet point's p'_b = 0
  /// become identity rows with p'_b = 0 in the solve, every column that references b moves to
  /// the point its value follows (or is dropped: p' = 0), and p'_b is set from it after the
  /// solve (restore_eliminated). The same system, solved the same; but BoomerAMG coarsens the
  /// one-sided [1, -1] rows into its coarse operators: on the cubic cavity of bench/flow its
  /// operator complexity fell from 7.7 to 3.2 and the pressure iterations from 5 to 4
  /// (docs/numerics.md, Cost). Kept as they were: points that another rank holds a copy of or
  /// takes as an overset donor (their rows there reference them), and chains that do not end.
  void eliminate_boundary_rows();
  /// p' at the eliminated boundary points from the points they follow (then the halo exchange).
  void restore_eliminated(std::vector<double>& dp) const;
  double contravariant(const std::array<std::vector<double>, 3>& u, int d, std::size_t q) const;
  /// What the flux through the face half a cell inward of boundary point m (face direction d,
  /// m = q + s e_d) has beyond m's velocity through the face metrics: from continuity, at m
  /// alone, or (along a line that find_closed_loops marks) averaged over m and q.
  /// closed_loop_ (bit t of each boundary point's entry): its whole line along tangential
  /// direction t is of one condition, closed on itself or ending at edges of that condition.
  void find_closed_loops();
  double half_face_shift(const std::array<std::vector<double>, 3>& u,
                         const std::array<std::vector<double>, 3>& flux_at, std::size_t m, int d,
                         int s) const;
  const Geometry& geo_;
  const BoundaryMap& bcs_;
  SparseRows matrix_;
  LinearSolver solver_;
  std::vector<double> dp_;
  std::vector<char> closed_loop_;  ///< per boundary point (find_closed_loops)
  /// The owned boundary points taken out of the system, each with the stored point whose p' it
  /// takes (-1: p' = 0); eliminate_boundary_rows.
  std::vector<std::pair<std::size_t, long>> eliminated_;
  long pinned_ = -1;
  bool conservative_ = false;
  bool full_system_ = false;
  bool neumann_only_ = false;  ///< no boundary fixes the pressure (on any rank)
  double balance_area_ = 0.0;  ///< sum |b^d| of the points balance_outflow() shifts
  /// divergence()'s work arrays, kept between calls (their size is the layout's): nodal_terms()
  /// fills them (central_ only where some block has a cross metric: cross_terms_).
  mutable Differences central_, flux_at_, grad_at_;
  /// Per direction d, a ring of upper_ring_[d].size() entries (the longest step in d of any
  /// block, Layout::stride): entry q % size holds the flux through the interior face between q
  /// and q + e_d as computed at q, which q + e_d takes up in the same call where it is a solved
  /// point that q precedes (no later point overwrites it first; other entries may be stale:
  /// never read). A ring, not a value per point: the faces are taken up at most a block plane
  /// later, so it stays in cache where a full array would stream through memory.
  mutable Differences upper_ring_;
  bool cross_terms_ = false;  ///< some block has a cross metric g^{dl} (d != l) not zero
};

}  // namespace carena::flow
