/// Voxelising a closed OBJ/STL mesh (assimp) into cubes.

#include "hull/voxel_hull.h"

namespace cox::hull {

VoxelHull VoxeliseMesh(const MeshVoxelDef& def) {
  throw HullError("mesh.path: " + def.path + ": mesh hulls are not implemented yet");
}

}  // namespace cox::hull
