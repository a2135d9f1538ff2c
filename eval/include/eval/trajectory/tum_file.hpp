#pragma once
// TUM RGB-D trajectory files (what evo's `evo_ape tum` reads): one pose per line,
// "timestamp tx ty tz qx qy qz qw", space separated, timestamp in seconds, unit Hamilton
// quaternion of the rotation, no header.

#include <filesystem>
#include <string>

#include "slammot/core/trajectory.hpp"

namespace slammot::eval {

/// One line per pose: stamp with 6 decimals (the association of evo matches stamps to 0.01 s),
/// position and quaternion with 9; qw >= 0 (q and -q are the same rotation). Throws
/// std::invalid_argument for a non-finite stamp or pose, naming its index.
std::string formatTumTrajectory(const Trajectory& poses);
void writeTumTrajectory(const std::filesystem::path& path, const Trajectory& poses);

}  // namespace slammot::eval
