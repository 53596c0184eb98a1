#include "physics/wind_shadow.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hull/voxel_hull.h"

namespace cox::physics {

Occluder BoatOccluder(const BoatModel& m, const Eigen::Vector3d& com, const Eigen::Matrix3d& R,
                      int owner) {
  Occluder o;
  const Eigen::Vector3d mid = 0.5 * (m.min_corner_m + m.max_corner_m);
  o.center_m = com + R * mid;
  o.rotation = R;
  o.half_m = 0.5 * (m.max_corner_m - m.min_corner_m);
  o.radius_m = o.half_m.norm();
  o.owner = owner;
  return o;
}

bool RayHitsBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double reach,
                const Occluder& box) {
  // Into the box frame, then the classic slab intersection.
  const Eigen::Vector3d o = box.rotation.transpose() * (origin - box.center_m);
  const Eigen::Vector3d d = box.rotation.transpose() * dir;
  double t0 = 0.0, t1 = reach;
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      if (std::fabs(o[a]) > box.half_m[a]) return false;
      continue;
    }
    double ta = (-box.half_m[a] - o[a]) / d[a];
    double tb = (box.half_m[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

int ComputeShadowMask(const BoatModel& m, const Eigen::Vector3d& com, const Eigen::Matrix3d& R,
                      int self, const std::vector<Occluder>& occluders,
                      const Eigen::Vector3d& wind_dir, double reach_m, double sea_level_m,
                      std::vector<uint8_t>* mask) {
  mask->assign(m.cube_count, 0);
  if (wind_dir.squaredNorm() < 1e-12 || occluders.empty()) return 0;
  const Eigen::Vector3d up = -wind_dir;  // rays go upwind

  // Broad phase: occluders near the capsule swept upwind from this boat.
  const Occluder* near[64];
  int n_near = 0;
  for (const auto& o : occluders) {
    if (o.owner == self) continue;
    const Eigen::Vector3d rel = o.center_m - com;
    const double along = std::clamp(rel.dot(up), 0.0, reach_m);
    const double dist = (rel - along * up).norm();
    if (dist <= o.radius_m + m.bounding_radius_m && rel.dot(up) > -o.radius_m - m.bounding_radius_m &&
        n_near < 64) {
      near[n_near++] = &o;
    }
  }
  if (n_near == 0) return 0;

  // Windward faces in the body frame: outward normal against the wind.
  const Eigen::Vector3d wind_b = R.transpose() * wind_dir;
  uint8_t windward = 0;
  for (int a = 0; a < 3; ++a) {
    if (wind_b[a] < -1e-9) windward |= static_cast<uint8_t>(1u << (2 * a));      // +axis face
    if (wind_b[a] > 1e-9) windward |= static_cast<uint8_t>(1u << (2 * a + 1));   // -axis face
  }

  // Narrow phase: one ray per dry cube with an exposed windward face.
  int count = 0;
  for (int i = 0; i < m.cube_count; ++i) {
    const uint8_t faces = m.exposed[i] & windward;
    if (!faces) continue;
    const Eigen::Vector3d p = com + R * Eigen::Vector3d(m.px[i], m.py[i], m.pz[i]);
    if (p.z() < sea_level_m - m.cube_size_m) continue;  // under water: no wind anyway
    for (int k = 0; k < n_near; ++k) {
      if (RayHitsBox(p, up, reach_m, *near[k])) {
        (*mask)[i] = faces;
        ++count;
        break;
      }
    }
  }
  return count;
}

}  // namespace cox::physics
