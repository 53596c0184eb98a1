#pragma once
/// The immutable description of one boat the physics reads every step, built
/// once from a BoatConfig: cube centres relative to the centre of mass, their
/// exposed-face masks, mass properties including point masses, and the points
/// (propeller, helm) in the same CoM-centred body frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "boat/boat_config.h"
#include "hull/voxel_hull.h"
#include "physics/foil.h"
#include "physics/hydro_params.h"

namespace cox::physics {

/// What the force loop reads per cube, packed in one 64-byte line (floats:
/// positions relative to the CoM need mm, not nm; the sums stay double).
struct alignas(64) HotCube {
  float px, py, pz;      ///< centre relative to the CoM, body axes
  float nx, ny, nz;      ///< facet normal (0 for an interior cube)
  float ox, oy, oz;      ///< facet plane offset from the centre: s/2 max|n_a| n
  float facet_q;         ///< 1/2 rho_w A_facet C(n): the water-law prefactor
  float hz;              ///< n_z^2: 1 horizontal facet, 0 vertical
  float rad_q;           ///< rho_w c_rad A_facet |n_z|: radiation damping per m/s of heave
  float facet_area;      ///< A_facet [m^2] (skin friction)
  uint8_t exposed;       ///< hull::Face bits
};

struct BoatModel {
  boat::BoatConfig config;
  HydroParams hydro;
  double cube_size_m{0.1};
  int cube_count{0};
  /// Cube centres relative to the CoM, body axes (SoA for the hot loop).
  std::vector<double> px, py, pz;
  std::vector<uint8_t> exposed;   ///< hull::Face bits per cube
  /// Smoothed outward surface normal (body axes) and facet area of each
  /// surface cube (0 inside): the staircase of voxel faces stands for the
  /// sloped hull surface it approximates, so pressure acts normal to the real
  /// surface (a sloped bow bottom gives lift, not form drag). The area is the
  /// exposed face area projected on the normal, which equals the true surface
  /// area of a staircase of any slope.
  std::vector<double> nx, ny, nz, facet_area;
  /// Facet plane distance from the cube centre along the normal where the
  /// hull knows its true surface (NaN: the staircase's plane is used).
  std::vector<double> facet_offset_m;
  std::vector<HotCube> hot;       ///< the same, packed for the force loop
  double mass_kg{0};              ///< cubes + point masses
  Eigen::Matrix3d inertia_com{Eigen::Matrix3d::Identity()};  ///< about CoM, body axes
  Eigen::Vector3d com_hull_m{0, 0, 0};    ///< CoM in the hull frame
  Eigen::Vector3d propeller_m{0, 0, 0};   ///< propeller, relative to CoM
  Eigen::Vector3d helm_m{0, 0, 0};        ///< driver's head, relative to CoM
  double bounding_radius_m{0};            ///< max |p| over cubes + half cube diagonal
  Eigen::Vector3d min_corner_m{0, 0, 0};  ///< relative to CoM
  Eigen::Vector3d max_corner_m{0, 0, 0};
  double keel_depth_below_com_m{0};       ///< CoM height above the keel
  std::vector<FoilModel> foils;           ///< lower unit, keel (relative to CoM)
  double length_m{0};                     ///< hull length (x extent), for Reynolds numbers
  int exposed_face_count{0};
};

/// Builds the model (voxelises the hull), the water laws' options from the
/// config's "hydro" object. Throws boat::ConfigError.
BoatModel BuildBoatModel(const boat::BoatConfig& config);

}  // namespace cox::physics
