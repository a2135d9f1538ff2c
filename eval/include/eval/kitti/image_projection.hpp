#pragma once
// Camera-side geometry of KITTI boxes: 3D corners, the 2D box in image 2, the observation angle.

#include <optional>

#include <Eigen/Core>

#include "slammot/core/conversions.hpp"

namespace slammot::eval {

/// The KITTI image the result files refer to (image_02), pixels.
struct ImageSize {
  int width_px = 1242;
  int height_px = 375;
};

/// 8 corners of a camera box in the rectified camera frame (devkit order: bottom face first,
/// then top; camera y points down, so the top face is at y - h).
Eigen::Matrix<double, 3, 8> cameraBoxCorners(const KittiCameraBox& box);

/// The 2D box (left, top, right, bottom) of the box's projection with P2, clipped to the image.
/// The box is first clipped against the plane z = near_m (edges crossing it are cut there), so a
/// box partly behind the camera still gets its true visible extent. nullopt when no part of it is
/// in front of the camera or the clipped box has no area (entirely outside the image).
std::optional<Eigen::Vector4d> projectBoxToImage(const KittiCameraBox& box,
                                                 const Eigen::Matrix<double, 3, 4>& P2,
                                                 const ImageSize& image = {}, double near_m = 0.1);

/// Observation angle alpha = rotation_y - atan2(x, z) of the box location in the rectified camera
/// frame, wrapped to [-pi, pi). This is the devkit's formula; on label_02/0000 it matches the
/// annotated alpha to a median 0.005 rad (measuring from camera 2's centre fits worse, 0.006).
double observationAlpha(const KittiCameraBox& box);

}  // namespace slammot::eval
