#include "eval/kitti/plausibility.hpp"

#include <cmath>
#include <cstdio>

#include <Eigen/LU>

namespace slammot::eval::plausibility {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOrthonormalTolerance = 1e-3;  // the files print 6-9 significant digits

// The one table. Bounds are generous (real data sits far inside them): they catch corrupt or
// hostile values, not unusual scenes.
const Rule kRules[] = {
    /* kBoxSize */ {0.0, 50.0, true, false, "m", "the longest KITTI label, a tram, is 35.2 m"},
    /* kPosition */ {-1000.0, 1000.0, false, false, "m", "within 1 km of the sensor"},
    /* kAngle */ {-4 * kPi, 4 * kPi, false, false, "rad", "within two turns"},
    /* kScore */ {-1e6, 1e6, false, false, "", "a logit or a probability"},
    /* kImageCoordinate */ {-1e5, 1e5, false, false, "px", "near a 1242x375 image"},
    /* kFrame */ {0.0, 1e6, false, true, "", "KITTI's longest tracking sequence has 1059 frames"},
    /* kTrackId */ {-1.0, 1e8, false, false, "", "-1 marks DontCare"},
    /* kPoseTranslation */ {-1e5, 1e5, false, false, "m", "within 100 km of the first pose"},
    /* kPoseStep */ {0.0, 50.0, false, false, "m", "500 m/s at 10 Hz"},
    /* kExtrinsicTranslation */ {-10.0, 10.0, false, false, "m", "sensors on one vehicle"},
    /* kFocalLength */ {0.0, 1e5, true, false, "px", "a camera's focal length"},
    /* kLatitude */ {-90.0, 90.0, true, true, "deg", "a latitude"},
    /* kLongitude */ {-180.0, 180.0, false, false, "deg", "a longitude"},
    /* kAltitude */ {-1000.0, 10000.0, false, false, "m", "on the Earth's surface"},
};
static_assert(sizeof(kRules) / sizeof(kRules[0]) == static_cast<int>(Quantity::kAltitude) + 1,
              "one rule per Quantity, in enum order");

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

}  // namespace

const Rule& rule(Quantity q) { return kRules[static_cast<int>(q)]; }

std::string describe(Quantity q) {
  const Rule& r = rule(q);
  std::string unit = *r.unit ? std::string(" ") + r.unit : "";
  return std::string("in ") + (r.lo_open ? "(" : "[") + number(r.lo) + ", " + number(r.hi) +
         (r.hi_open ? ")" : "]") + unit + " (" + r.why + ")";
}

std::optional<std::string> violation(Quantity q, double value) {
  const Rule& r = rule(q);
  const bool above_lo = r.lo_open ? value > r.lo : value >= r.lo;
  const bool below_hi = r.hi_open ? value < r.hi : value <= r.hi;
  if (std::isfinite(value) && above_lo && below_hi) return std::nullopt;
  return number(value) + " is not " + describe(q);
}

std::optional<std::string> rotationViolation(const Eigen::Matrix3d& R) {
  if (!R.allFinite()) return std::string("rotation has a non-finite entry");
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = R.determinant();
  if (err <= kOrthonormalTolerance && det > 0.0) return std::nullopt;
  return "rotation is not orthonormal with det > 0 (max |R^T R - I| = " + number(err) +
         ", det = " + number(det) + "; need <= " + number(kOrthonormalTolerance) + " and det > 0)";
}

}  // namespace slammot::eval::plausibility
