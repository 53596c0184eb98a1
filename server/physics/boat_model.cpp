#include "physics/boat_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

#include "math/contract.h"

namespace cox::physics {
namespace {

int64_t CellKey(int i, int j, int k) {
  // 21 bits per axis with an offset: grids up to a million cells a side.
  return (static_cast<int64_t>(i + (1 << 20)) << 42) | (static_cast<int64_t>(j + (1 << 20)) << 21) |
         static_cast<int64_t>(k + (1 << 20));
}

// Outward normals: the hull's own (the generator's exact shape, the same at
// every cube size) where it has them; otherwise the gradient of the occupancy
// smoothed over a sphere of 0.3 m, wide enough to see the slope of a staircase
// (one cell of rise per cell of run and shallower), narrow enough to keep the
// chine and the transom edges sharp at 0.1 m cubes.
void ComputeFacets(const hull::VoxelHull& hull, BoatModel* m) {
  std::unordered_set<int64_t> occupied;
  occupied.reserve(hull.cubes.size() * 2);
  for (const auto& c : hull.cubes) occupied.insert(CellKey(c.ix, c.iy, c.iz));
  const double area = hull.cube_size_m * hull.cube_size_m;
  const int kR = std::max(2, static_cast<int>(std::lround(0.3 / hull.cube_size_m)));
  const size_t n = hull.cubes.size();
  m->nx.assign(n, 0.0);
  m->ny.assign(n, 0.0);
  m->nz.assign(n, 0.0);
  m->facet_area.assign(n, 0.0);
  m->facet_offset_m.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < n; ++i) {
    const auto& c = hull.cubes[i];
    if (!c.exposed) continue;
    Eigen::Vector3d g(0, 0, 0);
    if (!c.surface_normal.isZero()) {
      g = c.surface_normal;
      m->facet_offset_m[i] = c.surface_offset_m;
    } else {
    for (int dx = -kR; dx <= kR; ++dx)
      for (int dy = -kR; dy <= kR; ++dy)
        for (int dz = -kR; dz <= kR; ++dz) {
          const int d2 = dx * dx + dy * dy + dz * dz;
          if (d2 == 0 || d2 > kR * kR + 1) continue;
          if (occupied.count(CellKey(c.ix + dx, c.iy + dy, c.iz + dz))) {
            g -= Eigen::Vector3d(dx, dy, dz) / std::sqrt(static_cast<double>(d2));
          }
        }
    // Fall back to the exposed faces' own normals where the neighbourhood is
    // symmetric (a one-cell-thin plate).
    if (g.norm() < 1e-6) {
      for (int a = 0; a < 3; ++a) {
        if (c.exposed & (1u << (2 * a))) g[a] += 1.0;
        if (c.exposed & (1u << (2 * a + 1))) g[a] -= 1.0;
      }
    }
    }
    if (g.norm() < 1e-6) continue;
    g.normalize();
    // Exposed face area projected on the normal (faces on the normal's side).
    double a_sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      if ((c.exposed & (1u << (2 * a))) && g[a] > 0) a_sum += area * g[a];
      if ((c.exposed & (1u << (2 * a + 1))) && g[a] < 0) a_sum -= area * g[a];
    }
    m->nx[i] = g.x();
    m->ny[i] = g.y();
    m->nz[i] = g.z();
    m->facet_area[i] = a_sum;
  }
}

// The per-cube constants of the force laws, computed once.
void PackHotCubes(BoatModel* m) {
  const auto& c = m->config.water_drag_coeff;
  const double q = 0.5 * m->hydro.water_density_kgpm3;
  m->hot.resize(m->cube_count);
  for (int i = 0; i < m->cube_count; ++i) {
    const Eigen::Vector3d n(m->nx[i], m->ny[i], m->nz[i]);
    const double hz = n.z() * n.z();
    // Facet plane: on the hull's true surface where known, else the plane of
    // the staircase, s/2 max|n_a| out from the centre.
    const double d = std::isnan(m->facet_offset_m[i]) ? 0.5 * m->cube_size_m * n.cwiseAbs().maxCoeff()
                                                       : m->facet_offset_m[i];
    const double coeff = c.x() * n.x() * n.x() + c.y() * n.y() * n.y() + c.z() * hz;
    HotCube& h = m->hot[i];
    h.px = static_cast<float>(m->px[i]);
    h.py = static_cast<float>(m->py[i]);
    h.pz = static_cast<float>(m->pz[i]);
    h.nx = static_cast<float>(n.x());
    h.ny = static_cast<float>(n.y());
    h.nz = static_cast<float>(n.z());
    h.ox = static_cast<float>(d * n.x());
    h.oy = static_cast<float>(d * n.y());
    h.oz = static_cast<float>(d * n.z());
    h.facet_q = static_cast<float>(q * m->facet_area[i] * coeff);
    h.hz = static_cast<float>(hz);
    h.facet_area = static_cast<float>(m->facet_area[i]);
    h.rad_q = static_cast<float>(m->hydro.water_density_kgpm3 * m->config.radiation_damping_mps *
                                 m->facet_area[i] * std::fabs(n.z()));
    h.exposed = m->exposed[i];
  }
}

}  // namespace

BoatModel BuildBoatModel(const boat::BoatConfig& config) {
  const hull::VoxelHull hull = boat::BuildHull(config);
  if (hull.cubes.empty()) {
    throw boat::ConfigError(config.source, "hull", "the hull has no cubes at this cube size");
  }
  BoatModel m;
  m.config = config;
  m.hydro = HydroParamsOf(config.hydro);
  m.cube_size_m = hull.cube_size_m;
  m.cube_count = static_cast<int>(hull.cubes.size());

  // Mass properties: cubes first, then the point masses (engine, crew).
  const double cube_mass = hull.Mass();
  const Eigen::Vector3d cube_com = hull.CentreOfMass();
  double mass = cube_mass;
  Eigen::Vector3d moment = cube_mass * cube_com;
  for (const auto& pm : config.point_masses) {
    if (!(pm.mass_kg >= 0.0) || !std::isfinite(pm.mass_kg)) {
      throw boat::ConfigError(config.source, "point_masses." + pm.name, "mass must be >= 0");
    }
    mass += pm.mass_kg;
    moment += pm.mass_kg * pm.position_m;
  }
  const Eigen::Vector3d com = moment / mass;
  // Parallel-axis shift of the hull inertia to the combined CoM, plus point masses.
  auto shift = [](double mk, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mk * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  Eigen::Matrix3d inertia = hull.InertiaAboutCom() + shift(cube_mass, cube_com - com);
  for (const auto& pm : config.point_masses) inertia += shift(pm.mass_kg, pm.position_m - com);

  m.mass_kg = mass;
  m.inertia_com = inertia;
  m.com_hull_m = com;

  // Cube centres relative to the CoM.
  m.px.reserve(hull.cubes.size());
  m.py.reserve(hull.cubes.size());
  m.pz.reserve(hull.cubes.size());
  m.exposed.reserve(hull.cubes.size());
  const double half_diag = 0.5 * std::sqrt(3.0) * hull.cube_size_m;
  for (const auto& c : hull.cubes) {
    const Eigen::Vector3d p = c.center_m - com;
    m.px.push_back(p.x());
    m.py.push_back(p.y());
    m.pz.push_back(p.z());
    m.exposed.push_back(c.exposed);
    m.bounding_radius_m = std::max(m.bounding_radius_m, p.norm() + half_diag);
    m.exposed_face_count += __builtin_popcount(c.exposed);
  }
  m.min_corner_m = hull.MinCorner() - com;
  m.max_corner_m = hull.MaxCorner() - com;
  m.keel_depth_below_com_m = -m.min_corner_m.z();
  m.length_m = m.max_corner_m.x() - m.min_corner_m.x();
  ComputeFacets(hull, &m);
  PackHotCubes(&m);

  // Propeller: below the helix point, where the outboard's lower unit is.
  const Eigen::Vector3d prop = config.helix_point_m - Eigen::Vector3d(0, 0, config.propeller_depth_m);
  m.propeller_m = prop - com;
  m.helm_m = config.helm_point_m - com;
  m.foils = BuildFoils(config.foils, com);
  // Contract: the force loop indexes every per-cube array by one cube count.
  const size_t n = static_cast<size_t>(m.cube_count);
  COX_DEMAND(m.px.size() == n && m.py.size() == n && m.pz.size() == n && m.exposed.size() == n &&
                 m.nx.size() == n && m.ny.size() == n && m.nz.size() == n &&
                 m.facet_area.size() == n && m.facet_offset_m.size() == n && m.hot.size() == n,
             "every per-cube array of the boat model has cube_count entries");
  COX_DEMAND(std::isfinite(m.mass_kg) && m.mass_kg > 0.0 && m.com_hull_m.allFinite(),
             "the boat model's mass and centre of mass are finite");
  return m;
}

}  // namespace cox::physics
