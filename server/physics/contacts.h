#pragma once
/// Contacts between boats, buoys and traffic vessels (docs/physics.md,
/// "Contacts"): a penalty force per touching pair, computed at the start of
/// each step from the bodies' poses and applied through the step with the
/// other forces.
///
/// Shapes: a boat is its real voxel set (HullSdf: the other body's points
/// read their distance to it), a buoy a capsule of spheres along its axis, a
/// vessel a box (waterline up by its height, down by its draft). Each pair
/// gathers every point within the contact skin of the other's surface into
/// one manifold (weighted point and normal, deepest penetration into the
/// skin, smallest gap), and one spring-damper acts along the normal:
///
///   F_n = m_eff (omega^2 depth + 2 zeta omega v_n),   >= 0
///
/// with m_eff the pair's effective mass along the normal at the contact
/// point, so every pair rings at the same frequency omega whatever it weighs,
/// plus Coulomb friction (regularised) along the slip. A speculative bound
/// keeps the surfaces from crossing within one step at any closing speed:
/// F_n is raised so the closing speed after the step is at most gap / dt.
///
/// Episodes: a pair's touches closer than `episode_gap_s` apart are one
/// episode; one ContactEvent per episode with a boat in it, once the touch
/// has ended for `report_after_release_s` (or has lasted `report_after_s`),
/// carrying the peak closing speed and the impulse so far. Pure.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "physics/broad_phase.h"
#include "physics/hull_sdf.h"
#include "physics/world_types.h"

namespace cox::physics {

/// One body as the contacts see it this step (world frame).
struct ContactBody {
  BodyKind kind{BodyKind::kBoat};
  uint32_t id{0};
  const std::string* name{nullptr};
  Eigen::Vector3d com_m{0, 0, 0};
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< body -> world
  Eigen::Vector3d velocity_mps{0, 0, 0};
  Eigen::Vector3d angular_velocity_radps{0, 0, 0};        ///< world
  double inv_mass{0};                                     ///< 0 = immovable (vessels)
  Eigen::Matrix3d inv_inertia{Eigen::Matrix3d::Zero()};   ///< world, about the CoM
  double radius_m{0};                                     ///< bounding sphere about the CoM
  const HullSdf* hull{nullptr};                           ///< boats
  double cell_m{0.1};                                     ///< boats: cube size (points are cube centres)
  double capsule_radius_m{0};                             ///< buoys
  double capsule_lo_m{0}, capsule_hi_m{0};                ///< buoys: along body z from the CoM
  Eigen::Vector3d half_m{0, 0, 0};                        ///< vessels: box half extents about com_m
};

/// Force and torque (about the CoM), world frame, for one body.
struct Wrench {
  Eigen::Vector3d force_n{0, 0, 0};
  Eigen::Vector3d torque_nm{0, 0, 0};
};

class Contacts {
 public:
  explicit Contacts(const ContactParams& p = {});
  void SetParams(const ContactParams& p) { p_ = p; }
  const ContactParams& params() const { return p_; }

  /// The wrenches (one per body, zeroed first) of the touches at time t for a
  /// step of dt; episodes advance. Allocation-free once warm (except a new
  /// episode or event).
  void Step(const std::vector<ContactBody>& bodies, double t_s, double dt_s, std::vector<Wrench>* wrenches);
  /// Episodes reported since the last call.
  std::vector<ContactEvent> TakeEvents();
  /// Pairs touching in the last step and pairs the broad phase passed on.
  int touching_pairs() const { return touching_; }
  int candidate_pairs() const { return static_cast<int>(pairs_.size()); }
  /// Forgets the episodes involving this body (it was removed or reset).
  void Forget(BodyKind kind, uint32_t id);

 private:
  struct Manifold {
    double weight{0};
    Eigen::Vector3d point{0, 0, 0}, normal{0, 0, 0};  ///< sums (weighted)
    double depth{0};        ///< deepest penetration into the skin
    double gap{1e9};        ///< smallest surface gap
    void Add(const Eigen::Vector3d& p, const Eigen::Vector3d& n_from_b_to_a, double gap_m, double skin);
  };
  struct Episode {
    BodyKind ka, kb;
    uint32_t a, b;
    double onset{0}, last{0};
    double peak_speed{0}, impulse{0}, peak_force{0};
    Eigen::Vector3d point{0, 0, 0};
    bool reported{false};
  };
  void Narrow(const ContactBody& a, const ContactBody& b, Manifold* m) const;
  void Respond(const ContactBody& a, const ContactBody& b, const Manifold& m, double dt, Wrench* wa,
               Wrench* wb, double* v_close, double* force) const;
  void Track(const ContactBody& a, const ContactBody& b, double t, double dt, double v_close,
             double force, const Eigen::Vector3d& point);
  void Report(const Episode& e);

  ContactParams p_;
  BroadPhase broad_;
  std::vector<BroadSphere> spheres_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<Episode> episodes_;
  std::vector<ContactEvent> events_;
  // Names of the bodies in episodes (looked up when reporting).
  const std::vector<ContactBody>* bodies_{nullptr};
  int touching_{0};
};

}  // namespace cox::physics
