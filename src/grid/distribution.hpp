// One-dimensional point distributions: uniform, or clustered at one or both ends with a given
// first spacing, by a hyperbolic tangent (Thompson, Warsi & Mastin 1985, "Numerical Grid
// Generation", sec. VIII.4; Vinokur 1983, J. Comput. Phys. 50, 215-234) or a geometric
// series.
#pragma once

#include <string>
#include <vector>

namespace carena::grid {

enum class StretchKind { Uniform, Tanh, Geometric };
/// Where the points cluster: at the start (s = 0), at the end, at both ends, or at the middle
/// (an odd number of points; a background grid around a body).
enum class StretchSide { Start, End, Both, Centre };

StretchKind stretch_kind_from_string(const std::string& name);
StretchSide stretch_side_from_string(const std::string& name);

struct Stretching {
  StretchKind kind = StretchKind::Uniform;
  StretchSide side = StretchSide::Start;
  /// First spacing (at each clustered end), in the length unit of the distribution.
  double first_spacing = 0.0;
};

/// `n` >= 2 increasing positions from 0 to `length` (exactly). Throws carena::Error when the
/// first spacing cannot be met (not positive, or a tanh asked to spread points out).
std::vector<double> distribution(int n, double length, const Stretching& stretching);

/// Geometric series from `first` at the start: spacing first * r^m, r solved for the length.
std::vector<double> geometric_distribution(int n, double length, double first);

/// The ratio r of a geometric series of n-1 cells with first spacing `first` and sum `length`.
double geometric_ratio(int n, double length, double first);

}  // namespace carena::grid
