#include "slammot/core/angles.hpp"

#include <cmath>

namespace slammot {

double wrapAngle(double angle_rad) {
  const double two_pi = 2.0 * M_PI;
  double a = std::fmod(angle_rad + M_PI, two_pi);
  if (a < 0.0) a += two_pi;
  return a - M_PI;
}

double angleDiff(double a_rad, double b_rad) { return wrapAngle(a_rad - b_rad); }

double yawFromRotationXY(double r00, double r10) { return std::atan2(r10, r00); }

}  // namespace slammot
