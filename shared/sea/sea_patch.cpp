// Per-boat sea patch: one inverted query per grid node, bilinear lookups after.

#include "sea/sea_patch.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>

// Bit-identical seas on every machine: never fuse a*b+c into an FMA (GCC
// contracts by default when the target has FMA, e.g. -march=native).
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace cox::sea {
namespace {

// Interpolation error budget (m) and the finest spacing we accept (m).
constexpr double kTolerance_m = 0.01;
constexpr double kMinSpacing_m = 0.05;
// Nodes per side cap: a 1024^2 patch is already 1M queries; larger asks get coarser.
constexpr int kMaxSide = 1024;

}  // namespace

void SeaPatch::Sample(const Sea& sea, double t, double cx, double cy, double half_extent_m,
                      double max_spacing_m) {
  current_ = sea.Current();
  // The hull sees the orbital motion without the trochoid's return flow.
  mean_flow_ = sea.SurfaceEulerianMean();
  // Velocity below the surface decays with one wavenumber: the peak's, which
  // carries most of the orbital energy (short waves decay faster, so this
  // overestimates their contribution at depth: conservative for drag).
  decay_k_ = sea.PeakWavenumber();
  calm_ = sea.IsCalm();
  calm_height_ = 0.0;
  if (calm_) {
    nx_ = ny_ = 0;
    return;
  }

  // Spacing: bilinear error <= h^2/8 (|z_xx| + |z_yy|) (standard tensor-product
  // bound), so h = sqrt(8 tol / curvature), capped and floored. The curvature
  // scale comes from Sea::CurvatureBound() (trochoid crests, steepness-capped).
  const double kappa = sea.CurvatureBound();
  double h = kappa > 0.0 ? std::sqrt(8.0 * kTolerance_m / kappa) : max_spacing_m;
  if (max_spacing_m > 0.0) h = std::min(h, max_spacing_m);  // a NaN cap is ignored
  h = std::max(h, kMinSpacing_m);

  // Grid covering [c - half, c + half] exactly with spacing <= h.
  const double half = half_extent_m > 0.0 ? half_extent_m : 0.0;  // also catches NaN
  int n = static_cast<int>(std::ceil(2.0 * half / h)) + 1;
  n = std::clamp(n, 2, kMaxSide);
  h_ = half > 0.0 ? 2.0 * half / (n - 1) : h;
  inv_h_ = 1.0 / h_;
  nx_ = ny_ = n;
  x0_ = cx - 0.5 * h_ * (n - 1);
  y0_ = cy - 0.5 * h_ * (n - 1);

  // resize() keeps capacity: no allocation once the patch has been this big.
  z_.resize(static_cast<size_t>(nx_) * ny_);
  vel_.resize(3 * z_.size());
  // Each node's inversion starts from its neighbour's rest-point offset: the
  // displacement changes little over h, so one pass usually suffices.
  Eigen::Vector2d row_start(0.0, 0.0);
  for (int j = 0; j < ny_; ++j) {
    const double y = y0_ + h_ * j;
    Eigen::Vector2d offset = row_start;
    for (int i = 0; i < nx_; ++i) {
      double z = 0.0;
      Eigen::Vector3d v;
      sea.SurfaceSample(x0_ + h_ * i, y, t, &z, &v, &offset);
      if (i == 0) row_start = offset;
      const size_t k = static_cast<size_t>(j) * nx_ + i;
      z_[k] = static_cast<float>(z);
      // Stored without the current (added back on lookup) to keep float precision.
      vel_[3 * k + 0] = static_cast<float>(v.x() - current_.x() - mean_flow_.x());
      vel_[3 * k + 1] = static_cast<float>(v.y() - current_.y() - mean_flow_.y());
      vel_[3 * k + 2] = static_cast<float>(v.z());
    }
  }
}

void SeaPatch::Blend(const SeaPatch& a, const SeaPatch& b, double alpha) {
  if (a.calm_ != b.calm_ || a.nx_ != b.nx_ || a.ny_ != b.ny_ || a.x0_ != b.x0_ || a.y0_ != b.y0_ ||
      a.h_ != b.h_) {
    throw std::invalid_argument("SeaPatch::Blend: patches are not on the same grid");
  }
  x0_ = a.x0_;
  y0_ = a.y0_;
  h_ = a.h_;
  inv_h_ = a.inv_h_;
  decay_k_ = a.decay_k_;
  nx_ = a.nx_;
  ny_ = a.ny_;
  calm_ = a.calm_;
  calm_height_ = a.calm_height_;
  current_ = a.current_;
  mean_flow_ = a.mean_flow_;
  z_.resize(a.z_.size());
  vel_.resize(a.vel_.size());
  const float w = static_cast<float>(alpha);
  for (size_t k = 0; k < z_.size(); ++k) z_[k] = a.z_[k] + w * (b.z_[k] - a.z_[k]);
  for (size_t k = 0; k < vel_.size(); ++k) vel_[k] = a.vel_[k] + w * (b.vel_[k] - a.vel_[k]);
}

bool SeaPatch::Covers(double x, double y, double r) const {
  if (calm_) return true;
  const double x1 = x0_ + h_ * (nx_ - 1), y1 = y0_ + h_ * (ny_ - 1);
  return x - r >= x0_ && x + r <= x1 && y - r >= y0_ && y + r <= y1;
}

namespace {

// Cell index and fraction along one axis, clamped to the patch.
inline void Locate(double p, double origin, double inv_h, int n, int* i, double* f) {
  double u = (p - origin) * inv_h;
  u = std::clamp(u, 0.0, static_cast<double>(n - 1));
  int c = static_cast<int>(u);
  c = std::min(c, n - 2);
  *i = c;
  *f = u - c;
}

}  // namespace

double SeaPatch::Height(double x, double y) const {
  if (calm_ || nx_ < 2) return calm_height_;
  int i = 0, j = 0;
  double fx = 0, fy = 0;
  Locate(x, x0_, inv_h_, nx_, &i, &fx);
  Locate(y, y0_, inv_h_, ny_, &j, &fy);
  const size_t k = static_cast<size_t>(j) * nx_ + i;
  // Same weights and order as Lookup(), so both give identical heights.
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  return w00 * z_[k] + w10 * z_[k + 1] + w01 * z_[k + nx_] + w11 * z_[k + nx_ + 1];
}

void SeaPatch::Lookup(double x, double y, double* height_m, Eigen::Vector3d* velocity_mps) const {
  double sx = 0.0, sy = 0.0;
  Lookup(x, y, height_m, velocity_mps, &sx, &sy);
}

}  // namespace cox::sea

namespace cox::sea {

void SeaPatch::Lookup(double x, double y, double* height_m, Eigen::Vector3d* velocity_mps,
                      double* slope_x, double* slope_y) const {
  if (calm_ || nx_ < 2) {
    *height_m = calm_height_;
    *velocity_mps = current_;
    *slope_x = *slope_y = 0.0;
    return;
  }
  int i = 0, j = 0;
  double fx = 0, fy = 0;
  Locate(x, x0_, inv_h_, nx_, &i, &fx);
  Locate(y, y0_, inv_h_, ny_, &j, &fy);
  const size_t k = static_cast<size_t>(j) * nx_ + i;
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  const size_t k10 = k + 1, k01 = k + nx_, k11 = k + nx_ + 1;
  const double z00 = z_[k], z10 = z_[k10], z01 = z_[k01], z11 = z_[k11];
  *height_m = w00 * z00 + w10 * z10 + w01 * z01 + w11 * z11;
  // Slope of the bilinear surface in this cell.
  *slope_x = ((1 - fy) * (z10 - z00) + fy * (z11 - z01)) * inv_h_;
  *slope_y = ((1 - fx) * (z01 - z00) + fx * (z11 - z10)) * inv_h_;
  for (int c = 0; c < 3; ++c) {
    (*velocity_mps)[c] = w00 * vel_[3 * k + c] + w10 * vel_[3 * k10 + c] + w01 * vel_[3 * k01 + c] +
                         w11 * vel_[3 * k11 + c] + current_[c];
  }
}

}  // namespace cox::sea
