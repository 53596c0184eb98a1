#pragma once
/// A course buoy as a floating rigid body on a mooring: a vertical cylinder
/// ballasted low (so it stands up and rights itself), buoyant by the water
/// it displaces under the local wave surface, damped by water drag, and
/// held by an elastic mooring line from its foot to a sinker on the seabed
/// right below its charted position. The line's rest length is chosen so it
/// is taut at `line_pretension_n` with the buoy upright on calm water: any
/// offset lengthens it and its pull leans back towards the sinker (a
/// pendulum of stiffness ~ pretension / depth, plus the line's elasticity);
/// it goes slack (no force) only when the buoy is pushed down. Pure: the
/// World steps it with the sea and the contact force; no clock, no I/O.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "physics/world_types.h"
#include "sea/gerstner.h"

namespace cox::physics {

class BuoyBody {
 public:
  /// Throws std::invalid_argument naming the field ("buoy 'B3': radius_m: ...").
  BuoyBody(BuoyId id, const BuoyDef& def, const sea::Sea& sea, double t_s);

  /// One semi-implicit Euler step of dt under the sea and an external force
  /// (world) applied at a world point (the contacts'). Resample the sea's
  /// surface every call with `sample_sea`; otherwise the last samples are
  /// carried forward along the surface's vertical velocity.
  void Step(const sea::Sea& sea, double t_s, double dt_s, bool sample_sea,
            const Eigen::Vector3d& contact_force_n, const Eigen::Vector3d& contact_torque_nm);
  /// Floats upright at rest on the line at its charted position.
  void Reset(const sea::Sea& sea, double t_s);

  BuoyState State() const;
  const BuoyDef& def() const { return def_; }
  BuoyId id() const { return id_; }
  double mass_kg() const { return def_.mass_kg; }
  /// Inverse inertia about the CoM, world axes.
  Eigen::Matrix3d InverseInertiaWorld() const;
  const Eigen::Vector3d& com() const { return p_; }
  const Eigen::Quaterniond& orientation() const { return q_; }
  const Eigen::Vector3d& velocity() const { return v_; }
  const Eigen::Vector3d& angular_velocity() const { return w_; }
  /// The cylinder's axis (world, up along the buoy) and its foot/top centres.
  Eigen::Vector3d Axis() const { return q_ * Eigen::Vector3d::UnitZ(); }
  Eigen::Vector3d Foot() const { return p_ - Axis() * def_.cg_height_m; }
  Eigen::Vector3d Top() const { return p_ + Axis() * (def_.height_m - def_.cg_height_m); }
  Eigen::Vector3d Sinker() const { return {def_.x_m, def_.y_m, -def_.mooring_depth_m}; }

 private:
  void SampleSea(const sea::Sea& sea, double t_s);
  double NominalDraft() const;
  double LineRestLength() const;

  BuoyId id_;
  BuoyDef def_;
  Eigen::Vector3d inertia_body_{1, 1, 1};  ///< principal, about the CoM
  Eigen::Vector3d p_{0, 0, 0}, v_{0, 0, 0}, w_{0, 0, 0};
  Eigen::Quaterniond q_{1, 0, 0, 0};
  // The local surface as a plane h0 + sx dx + sy dy around (sx0, sy0), with
  // the water's surface velocity; sampled at t_sample.
  double h0_{0}, slope_x_{0}, slope_y_{0}, t_sample_{0}, sample_x_{0}, sample_y_{0};
  Eigen::Vector3d water_v_{0, 0, 0};
  double tension_{0};
};

}  // namespace cox::physics
