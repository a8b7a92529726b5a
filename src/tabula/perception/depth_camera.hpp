// tabula::perception — a virtual Kinect-like depth camera: what a sensor would see of a scene,
// as an organized cloud, so that perception and the loop on perceived objects can be tested
// without a physics engine or a real camera.
//
// Model (every constant named in depth_camera.cpp):
//   - pinhole, scene::CameraIntrinsics (640×480, fx = fy = 525, cx = 319.5, cy = 239.5 by
//     default); pixel (u, v) is the ray through ((u − cx)/fx, (v − cy)/fy, 1) in the optical
//     frame C (x right, y down, z forward), the point stored at index v·width + u;
//   - visible surfaces only: ray casting against every object's convex solid (its face planes)
//     and the table top (a rectangle; its sides, legs and the floor are not modelled, so pixels
//     past the table's edge have no return), culled by each solid's projected bounding box;
//   - no return (NaN) outside [kMinRange_m, kMaxRange_m] of depth, or where the ray meets the
//     surface at more than kMaxIncidence_deg from its normal (grazing angles);
//   - Kinect noise (NoiseModel::Kinect): axial Gaussian noise with σ_z(z) = 0.0012 +
//     0.0019 (z − 0.4)² m (Nguyen, Izadi, Lovell, "Modeling Kinect sensor noise for improved 3D
//     reconstruction and tracking", 3DIMPVT 2012, eq. 6, for incidence below 60°), then
//     disparity quantization: the structured-light disparity d = f_d·b / z (focal f_d = 580 px
//     of the IR camera, baseline b = 0.075 m) is rounded to 1/8 pixel (Kinect's sub-pixel
//     disparity), z = f_d·b / d. Seeded: the same scene, camera and seed give the same cloud
//     bit for bit (our own normal deviates from a 64-bit Mersenne Twister, not the standard
//     library's distributions, whose output differs between implementations).
// The cloud's X_WC (written as the PCD's VIEWPOINT) is the camera pose.
#pragma once

#include <cstdint>

#include "tabula/perception/point_cloud.hpp"
#include "tabula/scene/scene.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::perception {

enum class NoiseModel { None, Kinect };

struct DepthCamera {
  scene::CameraIntrinsics intrinsics;
  geometry::Pose X_WC = geometry::Pose::Identity();  ///< the optical frame in the world
};

struct RenderOptions {
  NoiseModel noise = NoiseModel::Kinect;
  std::uint64_t seed = 0;
};

/// The default camera of a scene: in front of the table on the robot's side (the side of the
/// table's centre towards the robot base; −x of the world when the base is above the centre),
/// kDefaultHeight_m above the table top, pitched down kDefaultPitch_deg, looking at the table's
/// centre (as the real Kinect clouds were taken: about 0.6 m above, about 35° down).
DepthCamera default_camera(const scene::Scene& scene);

/// The scene file's camera (scene_io's "camera" field) with the default pose where it has none.
DepthCamera scene_camera(const scene::Scene& scene, const std::optional<scene::SceneCamera>& camera);

/// The organized cloud the camera sees (width × height points, NaN for no return, X_WC set).
PointCloud render(const scene::Scene& scene, const DepthCamera& camera,
                  const RenderOptions& options = {});

/// σ_z of the Kinect noise model above at depth z (metres).
double kinect_axial_sigma(double z_m);
/// A depth after the Kinect's 1/8-pixel disparity quantization (metres).
double quantize_kinect_depth(double z_m);

}  // namespace tabula::perception
