#pragma once
/// The description of one boat: hull, engine, propeller, drag coefficients and
/// the points the simulator needs (helix cube, propeller, helm/driver's head).
/// Defaults are seed 000 Table 2 (Duarry Brio 620 RIB + Suzuki DF140).
/// Units and conventions: docs/boat-config.md.

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "hull/voxel_hull.h"
#include "math/piecewise_linear.h"

namespace cox::boat {

/// Thrown for a bad boat file: message is "FILE: FIELD: REASON".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& field, const std::string& reason)
      : std::runtime_error(file + ": " + field + ": " + reason), file_(file), field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

enum class HullKind { kRib, kBox, kMesh };

struct HullConfig {
  HullKind kind{HullKind::kRib};
  hull::RibDef rib{};         ///< used when kind == kRib
  hull::BoxDef box{};         ///< used when kind == kBox
  hull::MeshVoxelDef mesh{};  ///< used when kind == kMesh (path relative to the boat file)
  double cube_size_m{0.1};    ///< the user's knob for the cube count; copied into rib/box/mesh
};

/// A concentrated mass (engine, crew, fuel) at a hull-frame point.
struct PointMass {
  std::string name;
  double mass_kg{0.0};
  Eigen::Vector3d position_m{0, 0, 0};
};

enum class PropulsionMode {
  kOpenWater,  ///< default: seed 000 eq. 7-13 with a propeller load torque from K_T, K_Q (seed 004)
  kLiteral,    ///< seed 000 eq. 7-14 as printed (no load on the engine)
};

struct EngineConfig {
  /// Full-throttle torque [N·m] against engine speed [rpm] (eq. 7: tau_e = T * f(rpm)).
  PiecewiseLinear torque_curve{{{500, 50}, {2000, 300}, {5000, 500}, {7000, 200}}};
  double k1_nm{20.0};           ///< eq. 8 constant friction [N·m]
  double k2{2.0};               ///< eq. 8 speed friction, multiplies omega in rev/s
  double k3{0.1};               ///< eq. 8 acceleration friction (adds to inertia)
  double inertia{18.5};         ///< eq. 10 engine inertia (state omega in rev/s)
  /// Part-throttle pumping loss: (1 - throttle) * pumping_loss * omega [N·m, omega in rev/s].
  /// A throttled engine's torque falls as it revs (the throttle plate limits the air),
  /// which "throttle x full-throttle curve" misses; without it a fixed throttle cannot
  /// hold a speed between 18 and 26 kn (docs/physics.md). 0 = eq. 7 as printed.
  double pumping_loss{4.0};
  double idle_rpm{750.0};       ///< idle governor target
  double max_rpm{7000.0};       ///< rev limiter
  /// Eq. 13: helix efficiency against |omega_h| [rpm] (literal mode).
  PiecewiseLinear helix_efficiency{{{500, 0.8}, {2000, 0.9}, {5000, 0.5}, {7000, 0.2}}};
  double differential_ratio{1.0};   ///< eq. 12 C_r
  double advance_ratio_coeff{1.9};  ///< eq. 14 C_a [N per rpm] (literal mode)
  /// Eq. 11 steering function: helix direction (x lateral, y forward) against helm angle [deg].
  PiecewiseLinear steering_x{{{-60, -1}, {-30, -0.5}, {0, 0}, {30, 0.5}, {60, 1}}};
  PiecewiseLinear steering_y{{{-60, -1}, {-30, -1}, {0, -1}, {30, -1}, {60, -1}}};
};

/// Open-water propeller (seed 004): T = K_T rho n^2 D^4, Q = K_Q rho n^2 D^5, J = V_a / (n D).
struct PropellerConfig {
  PropulsionMode mode{PropulsionMode::kOpenWater};
  double diameter_m{0.36};
  double gear_ratio{2.59};          ///< engine rev per propeller rev (DF140 lower unit)
  double wake_fraction{0.05};       ///< V_a = (1 - w) * V
  double reverse_efficiency{0.6};   ///< thrust factor when running astern
  double thrust_scale{1.0};         ///< calibration factor on thrust
  PiecewiseLinear kt{{{0.0, 0.55}, {0.4, 0.48}, {0.8, 0.38}, {1.2, 0.22}, {1.6, 0.0}}};
  PiecewiseLinear kq{{{0.0, 0.090}, {0.4, 0.082}, {0.8, 0.068}, {1.2, 0.045}, {1.7, 0.0}}};
};

struct BoatConfig {
  std::string name{"Duarry Brio 620 + Suzuki DF140"};
  std::string source{"<default>"};  ///< file it was loaded from, for messages
  HullConfig hull{};
  std::vector<PointMass> point_masses{};
  EngineConfig engine{};
  PropellerConfig propeller{};
  Eigen::Vector3d air_drag_coeff{8, 1, 6};      ///< per body axis (x, y, z), Table 2
  Eigen::Vector3d water_drag_coeff{0.5, 7, 1};  ///< per body axis (x, y, z), Table 2
  /// Hull-frame point inside the helix (engine) cube; must lie inside the hull.
  /// Default: 4 cm forward of the transom, centreline, 15 cm above the keel.
  Eigen::Vector3d helix_point_m{0.04, 0.0, 0.15};
  /// Propeller depth below the helix point (outboard lower unit) [m];
  /// default 0.45 m below the keel.
  double propeller_depth_m{0.5};
  /// Driver's head point (hull frame) for the camera and motion cueing.
  /// Default: standing behind the default RIB's console, 1.2 m above the deck.
  Eigen::Vector3d helm_point_m{2.175, -0.3, 1.75};
};

/// Seed 000 Table 2 defaults (the embedded default boat): BoatConfig{} plus
/// the engine, driver and passenger as point masses. deploy/boats/brio620.json.
BoatConfig DefaultBoatConfig();

/// Parses a boat from JSON; missing fields keep their defaults, present fields
/// are validated. Throws ConfigError(source, field, reason).
BoatConfig ParseBoatConfig(const nlohmann::json& j, const std::string& source);
/// Parses boat JSON text (a file's contents, a message). Throws ConfigError,
/// field "<json>" for text that is not JSON.
BoatConfig ParseBoatConfigText(const std::string& text, const std::string& source);
/// Loads and parses a boat file (JSON). Throws ConfigError (field "<file>"
/// when it cannot be read). The result's `source` is `path`.
BoatConfig LoadBoatConfig(const std::string& path);
/// Serialises every field (round-trips through ParseBoatConfig).
nlohmann::json BoatConfigToJson(const BoatConfig& c);

/// Builds the voxel hull the config describes (with cube_size_m applied) and
/// checks the hull-dependent fields (helix point inside the hull).
/// Throws ConfigError (hull errors are reported under field "hull").
hull::VoxelHull BuildHull(const BoatConfig& c);

}  // namespace cox::boat
