#pragma once
/// A hull described by equal cubes of different densities (seed 000 §2).
/// Hull frame: x forward, y to port, z up (metres). The generators put x = 0
/// at the transom, y = 0 on the centreline and z = 0 at the keel.

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace cox::hull {

/// Face bits, in the order +x, -x, +y, -y, +z, -z.
enum Face : uint8_t {
  kFacePosX = 1 << 0, kFaceNegX = 1 << 1,
  kFacePosY = 1 << 2, kFaceNegY = 1 << 3,
  kFacePosZ = 1 << 4, kFaceNegZ = 1 << 5,
  kAllFaces = 0x3f,
};

enum class Material : uint8_t { kRigid = 0, kInflatable = 1 };

struct Cube {
  Eigen::Vector3d center_m{0, 0, 0};  ///< cube centre in the hull frame
  Material material{Material::kRigid};
  double density_kgpm3{500.0};        ///< cube density
  uint8_t exposed{kAllFaces};         ///< faces not touching a neighbouring cube
  int ix{0}, iy{0}, iz{0};            ///< integer grid cell (centre = origin + (i + 0.5) * size)
  /// The shape's own outward surface normal near an exposed cube, and where
  /// that surface lies along it from the centre [m], from the generator's
  /// exact shape (zero normal when the hull has none: meshes, then the
  /// physics smooths the staircase itself). Independent of the cube size.
  Eigen::Vector3d surface_normal{0, 0, 0};
  double surface_offset_m{0.0};
};

/// Thrown by generators and the voxeliser. The message starts with the def
/// field at fault, "rib.beam_m: must be ...", "mesh.path: FILE: not closed ...",
/// so the boat loader can report it as field "hull.rib.beam_m".
class HullError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VoxelHull {
  double cube_size_m{0.1};
  Eigen::Vector3d grid_origin_m{0, 0, 0};  ///< hull-frame corner of cell (0,0,0)
  std::vector<Cube> cubes;

  double CubeVolume() const { return cube_size_m * cube_size_m * cube_size_m; }
  double Mass() const;                     ///< kg
  Eigen::Vector3d CentreOfMass() const;    ///< hull frame
  /// Inertia about the centre of mass (hull axes), including each cube's own inertia.
  Eigen::Matrix3d InertiaAboutCom() const;
  Eigen::Vector3d MinCorner() const;       ///< bounding box, hull frame
  Eigen::Vector3d MaxCorner() const;
  /// Index of the cube containing hull-frame point p, or -1. A linear scan:
  /// for load time (helix cube), not per physics step.
  int CubeAt(const Eigen::Vector3d& p) const;
  /// Number of exposed faces over all cubes.
  int ExposedFaceCount() const;
};

/// Recomputes every cube's `exposed` mask: a face is occluded when the
/// neighbouring grid cell holds a cube (seed 000: done once at load time).
void ComputeExposedFaces(VoxelHull& hull);

/// Parametric RIB: a rigid V-bottom hull (deadrise, bow rocker, beam tapering
/// to the bow) with inflatable tubes along both sides and round the bow.
/// The rigid hull is solid from the V-bottom up to the cockpit sole and hollow
/// above it (the cockpit) except for a console block; the tubes are circular,
/// centred over the chines. Shape and defaults: docs/boat-config.md.
struct RibDef {
  double length_m{6.2};             ///< overall, tube ends to tube nose
  double beam_m{2.5};               ///< overall beam including tubes
  double tube_diameter_m{0.5};
  double deadrise_deg{20.0};        ///< at the transom (rises towards the bow)
  double hull_depth_m{0.55};        ///< keel to deck at the transom; also the keel's rise at the stem
  double cube_size_m{0.1};
  double rigid_density_kgpm3{500.0};
  double inflatable_density_kgpm3{150.0};
  double sole_height_m{0.2};        ///< keel to cockpit floor at the transom (solid below)
  double bottom_thickness_m{0.1};   ///< least vertical thickness of the rigid bottom out to the chines
  double tube_height_m{0.45};       ///< keel to the tubes' centre at the transom
  double tube_aft_m{0.3};           ///< how far the tubes run aft of the transom
};
/// Left/right symmetric; cube densities are scaled a few per cent so the mass
/// is the shape's at any cube size. Throws HullError for non-positive or
/// inconsistent dimensions (names the field), or more than 2,000,000 cubes.
VoxelHull MakeRib(const RibDef& def);
/// Where MakeRib puts the console: centre of its aft face at sole level
/// (hull frame), for placing the driver. Throws HullError like MakeRib.
Eigen::Vector3d RibConsoleAft(const RibDef& def);

struct BoxDef {
  double length_m{2.0}, beam_m{1.0}, height_m{0.5};
  double cube_size_m{0.1};
  double density_kgpm3{500.0};
};
/// A solid box with x in [0, L], y in [-B/2, B/2], z in [0, H], each side
/// rounded to whole cubes. Throws HullError.
VoxelHull MakeBox(const BoxDef& def);

struct MeshVoxelDef {
  std::string path;                 ///< OBJ or STL (read with assimp)
  double cube_size_m{0.1};
  double scale{1.0};                ///< mesh units -> metres
  double density_kgpm3{500.0};
};
/// Voxelises a closed mesh: cells more than half inside, measured by ray parity
/// along z (nine jittered rays per column), become cubes; densities are scaled
/// so the mass is the mesh's at any cube size. The result is placed so x = 0 is
/// the aftmost point, y = 0 the centre, z = 0 the lowest point.
/// Throws HullError naming the file and why (unreadable, no triangles,
/// not closed (open edges or odd ray crossings), nothing inside, more than
/// 2,000,000 cubes).
VoxelHull VoxeliseMesh(const MeshVoxelDef& def);

}  // namespace cox::hull
