#include "physics/hull_sdf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cox::physics {
namespace {

// One chamfer pass over the grid in the given order, relaxing each cell from
// the 13 neighbours already visited in that order.
void ChamferPass(std::vector<float>* d, int nx, int ny, int nz, bool forward, float cell) {
  const float w1 = cell, w2 = cell * std::sqrt(2.0f), w3 = cell * std::sqrt(3.0f);
  auto idx = [&](int i, int j, int k) { return (static_cast<size_t>(k) * ny + j) * nx + i; };
  const int s = forward ? 1 : -1;
  // The 13 neighbours with (dk < 0) or (dk == 0, dj < 0) or (dk == 0, dj == 0, di < 0),
  // mirrored for the backward pass.
  struct Off { int di, dj, dk; float w; };
  Off offs[13];
  int n = 0;
  for (int dk = -1; dk <= 0; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (dk == 0 && (dj > 0 || (dj == 0 && di >= 0))) continue;
        const int m = std::abs(di) + std::abs(dj) + std::abs(dk);
        offs[n++] = {di * s, dj * s, dk * s, m == 1 ? w1 : (m == 2 ? w2 : w3)};
      }
  for (int kk = 0; kk < nz; ++kk) {
    const int k = forward ? kk : nz - 1 - kk;
    for (int jj = 0; jj < ny; ++jj) {
      const int j = forward ? jj : ny - 1 - jj;
      for (int ii = 0; ii < nx; ++ii) {
        const int i = forward ? ii : nx - 1 - ii;
        float best = (*d)[idx(i, j, k)];
        for (const Off& o : offs) {
          const int a = i + o.di, b = j + o.dj, c = k + o.dk;
          if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
          best = std::min(best, (*d)[idx(a, b, c)] + o.w);
        }
        (*d)[idx(i, j, k)] = best;
      }
    }
  }
}

}  // namespace

HullSdf::HullSdf(const BoatModel& model, double pad_m) : cell_(model.cube_size_m), pad_(pad_m) {
  const int pad_cells = static_cast<int>(std::ceil(pad_m / cell_)) + 1;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (int c = 0; c < model.cube_count; ++c) {
    const Eigen::Vector3d p(model.px[c], model.py[c], model.pz[c]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (model.cube_count == 0) lo = hi = Eigen::Vector3d::Zero();
  origin_ = lo - Eigen::Vector3d::Constant(pad_cells * cell_);
  nx_ = static_cast<int>(std::lround((hi.x() - lo.x()) / cell_)) + 1 + 2 * pad_cells;
  ny_ = static_cast<int>(std::lround((hi.y() - lo.y()) / cell_)) + 1 + 2 * pad_cells;
  nz_ = static_cast<int>(std::lround((hi.z() - lo.z()) / cell_)) + 1 + 2 * pad_cells;
  const size_t n = static_cast<size_t>(nx_) * ny_ * nz_;
  occupied_.assign(n, 0);
  auto cell_of = [&](const Eigen::Vector3d& p, int* i, int* j, int* k) {
    *i = static_cast<int>(std::lround((p.x() - origin_.x()) / cell_));
    *j = static_cast<int>(std::lround((p.y() - origin_.y()) / cell_));
    *k = static_cast<int>(std::lround((p.z() - origin_.z()) / cell_));
  };
  for (int c = 0; c < model.cube_count; ++c) {
    int i, j, k;
    cell_of(Eigen::Vector3d(model.px[c], model.py[c], model.pz[c]), &i, &j, &k);
    occupied_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i] = 1;
    if (model.exposed[c] != 0) surface_.emplace_back(model.px[c], model.py[c], model.pz[c]);
  }
  // Outside distance (to the nearest occupied cell centre) and inside distance
  // (to the nearest empty cell centre); the surface lies half a cell from each.
  const float big = 1e6f;
  std::vector<float> out(n), in(n);
  for (size_t c = 0; c < n; ++c) {
    out[c] = occupied_[c] ? 0.0f : big;
    in[c] = occupied_[c] ? big : 0.0f;
  }
  const float cf = static_cast<float>(cell_);
  for (auto* g : {&out, &in}) {
    ChamferPass(g, nx_, ny_, nz_, true, cf);
    ChamferPass(g, nx_, ny_, nz_, false, cf);
  }
  d_.resize(n);
  for (size_t c = 0; c < n; ++c) {
    d_[c] = occupied_[c] ? -(in[c] - 0.5f * cf) : out[c] - 0.5f * cf;
  }
}

bool HullSdf::Covers(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d u = (p - origin_) / cell_;
  return u.x() >= 0 && u.y() >= 0 && u.z() >= 0 && u.x() <= nx_ - 1 && u.y() <= ny_ - 1 &&
         u.z() <= nz_ - 1;
}

bool HullSdf::InsideCube(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d u = (p - origin_) / cell_;
  const long i = std::lround(u.x()), j = std::lround(u.y()), k = std::lround(u.z());
  if (i < 0 || j < 0 || k < 0 || i >= nx_ || j >= ny_ || k >= nz_) return false;
  return occupied_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i] != 0;
}

double HullSdf::Distance(const Eigen::Vector3d& p) const {
  Eigen::Vector3d n;
  return Distance(p, &n);
}

double HullSdf::Distance(const Eigen::Vector3d& p, Eigen::Vector3d* normal) const {
  const Eigen::Vector3d u = (p - origin_) / cell_;
  const Eigen::Vector3d top(nx_ - 1, ny_ - 1, nz_ - 1);
  const Eigen::Vector3d uc = u.cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(top);
  // Outside the grid: the distance to the grid's box plus the edge value.
  const double outside = (u - uc).norm() * cell_;
  const int i = std::min(static_cast<int>(uc.x()), nx_ - 2);
  const int j = std::min(static_cast<int>(uc.y()), ny_ - 2);
  const int k = std::min(static_cast<int>(uc.z()), nz_ - 2);
  const double fx = uc.x() - i, fy = uc.y() - j, fz = uc.z() - k;
  double c[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int e = 0; e < 2; ++e) c[a][b][e] = At(i + a, j + b, k + e);
  auto lerp = [](double x, double y, double t) { return x + (y - x) * t; };
  const double x00 = lerp(c[0][0][0], c[1][0][0], fx), x10 = lerp(c[0][1][0], c[1][1][0], fx);
  const double x01 = lerp(c[0][0][1], c[1][0][1], fx), x11 = lerp(c[0][1][1], c[1][1][1], fx);
  const double y0 = lerp(x00, x10, fy), y1 = lerp(x01, x11, fy);
  const double d = lerp(y0, y1, fz);
  // Gradient of the trilinear interpolant.
  const double gx = lerp(lerp(c[1][0][0] - c[0][0][0], c[1][1][0] - c[0][1][0], fy),
                         lerp(c[1][0][1] - c[0][0][1], c[1][1][1] - c[0][1][1], fy), fz);
  const double gy = lerp(x10 - x00, x11 - x01, fz);
  const double gz = y1 - y0;
  Eigen::Vector3d g(gx, gy, gz);
  if (outside > 0.0) g += (u - uc) * cell_;  // pull towards the box from beyond it
  const double gn = g.norm();
  *normal = gn > 1e-9 ? Eigen::Vector3d(g / gn) : Eigen::Vector3d::UnitX();
  return d + outside;
}

}  // namespace cox::physics
