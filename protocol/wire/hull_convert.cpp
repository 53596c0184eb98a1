#include "wire/hull_convert.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace cox::wire {

namespace {

constexpr size_t kMaxCubes = 2'000'000;
constexpr int kRun = 5;  // iy, iz, ix, count, material

void Set(const Eigen::Vector3d& v, Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

/// Drops outline points that lie within `tol` of the line through their neighbours.
std::vector<Eigen::Vector2d> Simplify(const std::vector<Eigen::Vector2d>& in, double tol) {
  if (in.size() < 4) return in;
  std::vector<Eigen::Vector2d> out;
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = out.empty() ? in[n - 1] : out.back();
    const Eigen::Vector2d& p = in[i];
    const Eigen::Vector2d& b = in[(i + 1) % n];
    const Eigen::Vector2d ab = b - a;
    const double len = ab.norm();
    const double dist = len > 1e-9 ? std::abs(ab.x() * (p - a).y() - ab.y() * (p - a).x()) / len : (p - a).norm();
    if (dist > tol) out.push_back(p);
  }
  return out;
}

}  // namespace

void ToWire(const std::string& type, const hull::VoxelHull& h, BoatHull* out) {
  out->Clear();
  out->set_boat_type(type);
  out->set_cube_size_m(h.cube_size_m);
  Set(h.grid_origin_m, out->mutable_grid_origin_m());
  if (h.cubes.empty()) return;
  // Cells ordered by iz, iy, ix; runs of neighbours along x of one material.
  std::vector<const hull::Cube*> cubes;
  cubes.reserve(h.cubes.size());
  for (const hull::Cube& c : h.cubes) cubes.push_back(&c);
  std::sort(cubes.begin(), cubes.end(), [](const hull::Cube* a, const hull::Cube* b) {
    return std::tie(a->iz, a->iy, a->ix) < std::tie(b->iz, b->iy, b->ix);
  });
  auto* runs = out->mutable_runs();
  for (size_t i = 0; i < cubes.size();) {
    const hull::Cube& first = *cubes[i];
    size_t j = i + 1;
    while (j < cubes.size() && cubes[j]->iz == first.iz && cubes[j]->iy == first.iy &&
           cubes[j]->ix == first.ix + static_cast<int>(j - i) && cubes[j]->material == first.material) {
      ++j;
    }
    for (int v : {first.iy, first.iz, first.ix, static_cast<int>(j - i), static_cast<int>(first.material)}) {
      runs->Add(v);
    }
    i = j;
  }
  Set(h.MinCorner(), out->mutable_min_m());
  Set(h.MaxCorner(), out->mutable_max_m());
  out->set_mass_kg(h.Mass());
  // Plan outline: the widest cube of each x slice, at the slice's centre,
  // and the ends at the bounding box; starboard aft to forward, port back.
  std::map<int, std::pair<int, int>> slices;  // ix -> (lowest iy, highest iy)
  for (const hull::Cube& c : h.cubes) {
    auto [it, fresh] = slices.try_emplace(c.ix, c.iy, c.iy);
    if (!fresh) {
      it->second.first = std::min(it->second.first, c.iy);
      it->second.second = std::max(it->second.second, c.iy);
    }
  }
  const double s = h.cube_size_m;
  const Eigen::Vector3d o = h.grid_origin_m;
  std::vector<Eigen::Vector2d> stbd, port;
  for (auto it = slices.begin(); it != slices.end(); ++it) {
    const bool first = it == slices.begin(), last = std::next(it) == slices.end();
    const double y0 = o.y() + it->second.first * s, y1 = o.y() + (it->second.second + 1) * s;
    std::vector<double> xs;
    if (first) xs.push_back(o.x() + it->first * s);
    xs.push_back(o.x() + (it->first + 0.5) * s);
    if (last) xs.push_back(o.x() + (it->first + 1) * s);
    for (double x : xs) {
      stbd.emplace_back(x, y0);
      port.emplace_back(x, y1);
    }
  }
  std::vector<Eigen::Vector2d> ring = stbd;
  ring.insert(ring.end(), port.rbegin(), port.rend());
  for (const Eigen::Vector2d& p : Simplify(ring, 0.25 * s)) {
    out->add_outline_xy(static_cast<float>(p.x()));
    out->add_outline_xy(static_cast<float>(p.y()));
  }
}

hull::VoxelHull FromWire(const BoatHull& w) {
  const std::string who = "hull '" + w.boat_type() + "': ";
  if (!(w.cube_size_m() > 0 && w.cube_size_m() <= 10)) {
    throw HullWireError(who + "cube_size_m " + std::to_string(w.cube_size_m()) + " not in (0, 10] m");
  }
  if (w.runs_size() % kRun != 0) {
    throw HullWireError(who + "runs: " + std::to_string(w.runs_size()) + " numbers, not whole runs of 5");
  }
  hull::VoxelHull h;
  h.cube_size_m = w.cube_size_m();
  h.grid_origin_m = {w.grid_origin_m().x(), w.grid_origin_m().y(), w.grid_origin_m().z()};
  size_t total = 0;
  for (int i = 0; i < w.runs_size(); i += kRun) {
    const int count = w.runs(i + 3), material = w.runs(i + 4);
    if (count < 1) throw HullWireError(who + "runs[" + std::to_string(i / kRun) + "]: count " + std::to_string(count) + " < 1");
    if (material != 0 && material != 1) {
      throw HullWireError(who + "runs[" + std::to_string(i / kRun) + "]: material " + std::to_string(material) +
                          " is not 0 (rigid) or 1 (inflatable)");
    }
    total += static_cast<size_t>(count);
    if (total > kMaxCubes) throw HullWireError(who + "more than 2,000,000 cubes");
  }
  h.cubes.reserve(total);
  const double s = h.cube_size_m;
  for (int i = 0; i < w.runs_size(); i += kRun) {
    for (int k = 0; k < w.runs(i + 3); ++k) {
      hull::Cube c;
      c.iy = w.runs(i);
      c.iz = w.runs(i + 1);
      c.ix = w.runs(i + 2) + k;
      c.material = static_cast<hull::Material>(w.runs(i + 4));
      c.center_m = h.grid_origin_m + Eigen::Vector3d(c.ix + 0.5, c.iy + 0.5, c.iz + 0.5) * s;
      h.cubes.push_back(c);
    }
  }
  if (!h.cubes.empty() && w.mass_kg() > 0) {
    const double rho = w.mass_kg() / (static_cast<double>(h.cubes.size()) * h.CubeVolume());
    for (hull::Cube& c : h.cubes) c.density_kgpm3 = rho;
  }
  hull::ComputeExposedFaces(h);
  return h;
}

}  // namespace cox::wire
