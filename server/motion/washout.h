#pragma once
/// Classical washout (Reid & Nahon 1985; Nahon & Reid 1990), the motion-cueing
/// algorithm of seed 000 §3: the specific force and angular velocity at the
/// driver's head become a platform pose that gives the onset of every motion
/// and returns to neutral, with sustained surge/sway forces rendered by tilting
/// the platform so gravity supplies them ("tilt coordination").
///
///  f, omega --scale/limit--> f_s, omega_s
///  translation: a = R(beta) f_s + g_vec -> s^3/((s^2+2 zeta wn s+wn^2)(s+wb)) -> 1/s^2 -> x, y, z
///  tilt:        f_s.x, f_s.y -> LP (zeta, wn) -> asin(./g) -> limit, rate limit -> roll, pitch
///  rotation:    omega_s -> Euler-rate transform T(beta) -> s^2/(s^2+2 zeta wn s+wn^2) -> 1/s
///  pose = translation, tilt + rotation
///
/// R(beta) and T(beta) use the platform's own attitude of the previous step, as
/// in Reid & Nahon: the translational channel works on the platform's inertial
/// acceleration, so tilting the platform removes the gravity component it adds.
/// That coupling is what brings a surge step's excursion below zero while the
/// tilt builds (SPEC §1 reference figures). Pure code: no I/O, no clock, no
/// allocation per step. Units: docs/motion.md.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "motion/linear_filter.h"
#include "motion/platform_pose.h"

namespace cox::motion {

/// One high-pass channel: 2nd order (zeta, wn) times an optional 1st order wb.
struct HighPassParams {
  double zeta{1.0};      ///< damping ratio, > 0
  double wn_radps{1.0};  ///< 2nd-order break frequency [rad/s], > 0
  double wb_radps{0.0};  ///< 1st-order break [rad/s], >= 0 (0 = no 1st-order stage)
};

/// Tilt coordination (sustained surge and sway rendered by gravity).
struct TiltParams {
  bool enabled{true};
  double zeta{1.0};                              ///< low-pass damping ratio, > 0
  double wn_radps{5.0};                          ///< low-pass break frequency [rad/s], > 0
  double rate_limit_radps{0.05235987755982988};  ///< 3 deg/s: below the canal threshold, so the
                                                 ///< tilt is not felt as rotation
  double limit_rad{0.3490658503988659};  ///< 20 deg: leaves 5 deg of the 25 deg range for onsets
};

/// Every washout parameter. Defaults are SPEC §1's reference set.
struct WashoutParams {
  /// Gain K on the specific force minus gravity (f - (0,0,g)), per surge, sway, heave.
  std::array<double, 3> force_scale{1.0, 1.0, 1.0};
  /// Per-axis limit on the scaled K (f - (0,0,g)) [m/s^2]; default 0.5 g (seed 000 Table 1).
  double force_limit_mps2{0.5 * 9.80665};
  /// Gain on the angular velocity, per roll, pitch, yaw axis.
  std::array<double, 3> rate_scale{1.0, 1.0, 1.0};
  /// Per-axis limit on the scaled angular velocity [rad/s]; default 90 deg/s (a RIB
  /// rolls at well under that; beyond it the input is a glitch, not motion).
  double rate_limit_radps{1.5707963267948966};
  /// Translational high-pass per surge, sway, heave (3rd order: wb must be > 0).
  std::array<HighPassParams, 3> translational_hp{
      {{1.0, 4.0, 1.0}, {1.0, 4.0, 1.0}, {1.0, 4.0, 1.0}}};
  TiltParams tilt{};
  /// Rotational high-pass per roll, pitch, yaw.
  std::array<HighPassParams, 3> rotational_hp{{{1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}}};
  double gravity_mps2{9.80665};
};

/// Throws std::invalid_argument("FIELD: REASON") naming the first bad field
/// with its config key (e.g. "translational_hp.surge.wn_radps: must be > 0").
void ValidateWashoutParams(const WashoutParams& p);

/// Per step input at the driver's head, body frame (x fwd, y port, z up).
struct WashoutInput {
  Eigen::Vector3d specific_force_mps2{0.0, 0.0, 9.80665};  ///< at rest (0, 0, +g)
  Eigen::Vector3d angular_velocity_radps{0.0, 0.0, 0.0};   ///< right-handed about body x, y, z
};

/// Every mutable number of one washout. Zero-initialised = platform at rest.
struct WashoutState {
  std::array<FilterState, 3> translation{};  ///< surge, sway, heave (neutral frame)
  std::array<FilterState, 2> tilt_lp{};      ///< body x, y specific force
  std::array<FilterState, 3> rotation{};     ///< roll, pitch, yaw
  double tilt_roll_rad{0.0};
  double tilt_pitch_rad{0.0};
  PlatformPose pose{};  ///< last output
  uint64_t steps{0};
};

struct WashoutOutput {
  PlatformPose pose{};                                      ///< relative to neutral
  Eigen::Vector3d velocity_mps{0, 0, 0};                    ///< translational, neutral frame
  Eigen::Vector3d acceleration_mps2{0, 0, 0};               ///< translational, neutral frame
  Eigen::Vector3d felt_specific_force_mps2{0, 0, 9.80665};  ///< on the platform, platform frame
  double tilt_roll_rad{0.0}, tilt_pitch_rad{0.0};  ///< the tilt-coordination share of the attitude
  uint32_t flags{0};                               ///< SaturationFlag bits
};

/// The washout model: parameters plus their discretisation for the current dt
/// (recomputed only when dt changes). State lives in WashoutState.
class Washout {
 public:
  /// Throws std::invalid_argument for invalid parameters (see ValidateWashoutParams).
  explicit Washout(const WashoutParams& params);

  /// One step of length dt_s (> 0; tested from 1/1000 to 1/60 s). NaN/inf
  /// inputs are replaced by the rest input and flagged; a non-finite state is
  /// reset to rest and flagged. Never allocates.
  WashoutOutput Step(const WashoutInput& in, double dt_s, WashoutState& state);

  const WashoutParams& params() const { return params_; }

 private:
  void Discretise(double dt_s);

  WashoutParams params_;
  double dt_s_{0.0};
  std::array<DiscreteFilter, 3> translation_{};
  std::array<DiscreteFilter, 2> tilt_{};
  std::array<DiscreteFilter, 3> rotation_{};
};

}  // namespace cox::motion
