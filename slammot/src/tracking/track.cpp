#include "slammot/tracking/track.hpp"

namespace slammot {

Box3 Track::boxWorld() const { return boxAt(current()); }

Box3 Track::boxAt(const ObjectNode& n) const {
  Box3 b;
  b.center_m = Eigen::Vector3d(n.pose[0], n.pose[1], n.pose[2]);
  b.yaw_rad = n.pose[3];
  b.length_m = size_m.x();
  b.width_m = size_m.y();
  b.height_m = size_m.z();
  return b;
}

}  // namespace slammot
