// The virtual depth camera (see depth_camera.hpp): ray casting against convex solids, Kinect noise.
#include "tabula/perception/depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace tabula::perception {
namespace {

using geometry::Vec3;

/// Default camera (issue 9, item 3; the real clouds: about 0.47-0.6 m above the support,
/// pitched down about 35°).
constexpr double kDefaultHeight_m = 0.6;
constexpr double kDefaultPitch_deg = 35.0;
/// A Kinect v1 returns nothing nearer than about 0.5 m (the real cloud's NaN band begins at
/// 0.5-0.55 m) and is unusable beyond about 4 m.
constexpr double kMinRange_m = 0.5;
constexpr double kMaxRange_m = 4.0;
/// No return where the ray meets the surface more than this far from its normal: the projected
/// pattern is too stretched to be matched (the real cloud keeps the floor up to about 80°).
constexpr double kMaxIncidence_deg = 80.0;
/// Nguyen, Izadi, Lovell 2012, eq. 6: σ_z(z) = a + b (z − z0)² m.
constexpr double kNoiseA_m = 0.0012;
constexpr double kNoiseB_per_m = 0.0019;
constexpr double kNoiseZ0_m = 0.4;
/// Kinect v1 disparity: IR focal length (px), projector-camera baseline (m), 1/8 px sub-pixel steps.
constexpr double kDisparityFocal_px = 580.0;
constexpr double kBaseline_m = 0.075;
constexpr double kDisparitySteps_per_px = 8.0;
/// Face planes closer than this (normal components, offset in metres) are one plane.
constexpr double kSamePlane = 1e-9;
/// A ray this close to parallel to a face plane does not cross it.
constexpr double kParallel = 1e-12;
/// Corners of a bounding box nearer than this in front of the camera make it cull nothing.
constexpr double kMinCullDepth_m = 1e-3;
/// Labels written with the cloud: ground truth for scoring segmentation.
constexpr std::uint32_t kTableLabel = 1;
constexpr std::uint32_t kFirstObjectLabel = 2;

struct Plane {
  Vec3 n;     ///< outward unit normal
  double h;   ///< n·x ≤ h inside
};

std::vector<Plane> face_planes(const geometry::ConvexSolid& solid) {
  std::vector<Plane> planes;
  const auto& v = solid.vertices();
  for (const auto& t : solid.triangles()) {
    Vec3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.norm() == 0) continue;
    n.normalize();
    const Plane p{n, n.dot(v[t[0]])};
    const bool seen = std::any_of(planes.begin(), planes.end(), [&](const Plane& q) {
      return (q.n - p.n).cwiseAbs().maxCoeff() < kSamePlane && std::abs(q.h - p.h) < kSamePlane;
    });
    if (!seen) planes.push_back(p);
  }
  return planes;
}

/// A 64-bit Mersenne Twister and Box-Muller: the same deviates on every standard library.
class NormalDeviates {
 public:
  explicit NormalDeviates(std::uint64_t seed) : engine_(seed) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double kTo01 = 1.0 / 9007199254740992.0;  // 2^-53
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * kTo01;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * kTo01;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

struct PixelRect {
  int u0, v0, u1, v1;  ///< inclusive-exclusive
};

/// The pixels where the solid's bounding box can appear.
PixelRect projected_rect(const geometry::ConvexSolid& solid, const DepthCamera& camera) {
  const scene::CameraIntrinsics& k = camera.intrinsics;
  const PixelRect whole{0, 0, k.width, k.height};
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& p : solid.vertices()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const geometry::Pose X_CW = camera.X_WC.inverse();
  double umin = std::numeric_limits<double>::infinity(), vmin = umin, umax = -umin, vmax = -umin;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    const Vec3 p_C = X_CW * corner;
    if (p_C.z() < kMinCullDepth_m) return whole;
    const double u = k.fx * p_C.x() / p_C.z() + k.cx, v = k.fy * p_C.y() / p_C.z() + k.cy;
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
  auto clamp = [](double x, int n) { return static_cast<int>(std::clamp(x, 0.0, double(n))); };
  return {clamp(std::floor(umin), k.width), clamp(std::floor(vmin), k.height),
          clamp(std::floor(umax) + 1, k.width), clamp(std::floor(vmax) + 1, k.height)};
}

}  // namespace

double kinect_axial_sigma(double z_m) {
  return kNoiseA_m + kNoiseB_per_m * (z_m - kNoiseZ0_m) * (z_m - kNoiseZ0_m);
}

double quantize_kinect_depth(double z_m) {
  const double fb = kDisparityFocal_px * kBaseline_m;
  const double d = std::round(fb / z_m * kDisparitySteps_per_px) / kDisparitySteps_per_px;
  return d > 0 ? fb / d : std::numeric_limits<double>::infinity();
}

DepthCamera default_camera(const scene::Scene& scene) {
  const Vec3 c = scene.table.X_WT.translation();
  Eigen::Vector2d towards_robot = scene.robot.X_WB.translation().head<2>() - c.head<2>();
  if (towards_robot.norm() < kMinCullDepth_m) towards_robot = {-1.0, 0.0};
  towards_robot.normalize();
  const double pitch = kDefaultPitch_deg * std::numbers::pi / 180.0;
  const double back = kDefaultHeight_m / std::tan(pitch);
  const Vec3 p = c + Vec3(towards_robot.x(), towards_robot.y(), 0) * back +
                 Vec3::UnitZ() * kDefaultHeight_m;
  const Vec3 forward = (c - p).normalized();
  const Vec3 right = forward.cross(Vec3::UnitZ()).normalized();
  const Vec3 down = forward.cross(right);
  DepthCamera camera;
  camera.X_WC.linear().col(0) = right;
  camera.X_WC.linear().col(1) = down;
  camera.X_WC.linear().col(2) = forward;
  camera.X_WC.translation() = p;
  return camera;
}

DepthCamera scene_camera(const scene::Scene& scene, const std::optional<scene::SceneCamera>& camera) {
  DepthCamera result = default_camera(scene);
  if (camera) {
    result.intrinsics = camera->intrinsics;
    if (camera->X_WC) result.X_WC = *camera->X_WC;
  }
  return result;
}

PointCloud render(const scene::Scene& scene, const DepthCamera& camera, const RenderOptions& options) {
  const scene::CameraIntrinsics& k = camera.intrinsics;
  const std::size_t n = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> depth(n, kInf);
  std::vector<double> cos_incidence(n, 0.0);
  std::vector<std::uint32_t> label(n, 0);
  const Eigen::Matrix3d R = camera.X_WC.linear();
  const Vec3 o = camera.X_WC.translation();
  auto ray_W = [&](int u, int v) {
    return Vec3(R * Vec3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0));  // t along it is depth z
  };

  // The table top: the rectangle z = top in T's frame, seen from above.
  const geometry::Pose X_TW = scene.table.X_WT.inverse();
  const Vec3 o_T = X_TW * o;
  const Eigen::Matrix3d R_TW = X_TW.linear();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Vec3 d_T = R_TW * ray_W(u, v);
      if (o_T.z() <= 0 || d_T.z() >= 0) continue;
      const double t = -o_T.z() / d_T.z();
      const Vec3 hit = o_T + t * d_T;
      if (std::abs(hit.x()) > scene.table.size.x() / 2 || std::abs(hit.y()) > scene.table.size.y() / 2) {
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      depth[i] = t;
      cos_incidence[i] = -d_T.z() / d_T.norm();
      label[i] = kTableLabel;
    }
  }

  // Objects: the entering face of each ray through a solid, nearest first.
  for (std::size_t obj = 0; obj < scene.objects.size(); ++obj) {
    const geometry::ConvexSolid solid = scene::solid_of(scene.objects[obj]);
    const std::vector<Plane> planes = face_planes(solid);
    const PixelRect rect = projected_rect(solid, camera);
    for (int v = rect.v0; v < rect.v1; ++v) {
      for (int u = rect.u0; u < rect.u1; ++u) {
        const Vec3 d = ray_W(u, v);
        double t_near = 0, t_far = kInf;
        const Plane* entering = nullptr;
        for (const Plane& p : planes) {
          const double denom = p.n.dot(d);
          const double dist = p.h - p.n.dot(o);
          if (std::abs(denom) < kParallel) {
            if (dist < 0) {
              t_near = kInf;
              break;
            }
            continue;
          }
          const double t = dist / denom;
          if (denom < 0) {
            if (t > t_near) {
              t_near = t;
              entering = &p;
            }
          } else {
            t_far = std::min(t_far, t);
          }
          if (t_near > t_far) break;
        }
        const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
        if (entering == nullptr || t_near > t_far || t_near >= depth[i]) continue;
        depth[i] = t_near;
        cos_incidence[i] = -entering->n.dot(d) / d.norm();
        label[i] = kFirstObjectLabel + static_cast<std::uint32_t>(obj);
      }
    }
  }

  PointCloud cloud;
  cloud.width = k.width;
  cloud.height = k.height;
  cloud.X_WC = camera.X_WC;
  cloud.points.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  cloud.label.assign(n, 0);
  const double min_cos = std::cos(kMaxIncidence_deg * std::numbers::pi / 180.0);
  NormalDeviates noise(options.seed);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      double z = depth[i];
      if (!(z >= kMinRange_m && z <= kMaxRange_m) || cos_incidence[i] < min_cos) continue;
      if (options.noise == NoiseModel::Kinect) {
        z = quantize_kinect_depth(z + kinect_axial_sigma(z) * noise.next());
      }
      cloud.points[i] = Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx * z),
                                        static_cast<float>((v - k.cy) / k.fy * z),
                                        static_cast<float>(z));
      cloud.label[i] = label[i];
    }
  }
  return cloud;
}

}  // namespace tabula::perception
