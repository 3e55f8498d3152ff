// The surface distribution of a flow run's walls (flow::wall_samples): the pressure and skin
// friction coefficients along each chosen wall's first grid line, written as
// wall_distribution.csv and plotted as wall_distribution.png, and the skin friction at chosen
// stations x (interpolated linearly between the samples that bracket them).
#pragma once

#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "flow/wall_loads.hpp"

namespace carena::flow {

/// Cf = |tau_w| / q signed by the shear's x component (positive where the fluid drags the wall
/// downstream); q = rho V^2 / 2.
double skin_friction(const WallSample& s, double q);

/// The first pair of consecutive samples of one patch that brackets x = xs: the first's index
/// and the weight of the second; none when no patch's samples bracket it.
std::optional<std::pair<std::size_t, double>> wall_station(const std::vector<WallSample>& samples,
                                                           double xs);

/// Writes folder/wall_distribution.csv (x, y, z, Cp, Cf, tau) and folder/wall_distribution.png.
void write_wall_distribution(const std::filesystem::path& folder,
                             const std::vector<WallSample>& samples, double q);

}  // namespace carena::flow
