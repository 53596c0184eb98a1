// Per-boat sea patch: one inverted query per grid node, bilinear lookups after.

#include "sea/sea_patch.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>

#include "math/contract.h"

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
  // Contract: a NaN centre would index the grid with NaN (undefined behaviour).
  COX_DEMAND(std::isfinite(t) && std::isfinite(cx) && std::isfinite(cy),
             "the sea sample patch's centre and time are finite");
  current_ = sea.Current();
  // The hull sees the orbital motion without the trochoid's return flow.
  mean_flow_ = sea.SurfaceEulerianMean();
  // Velocity below the surface decays with one wavenumber: the peak's, which
  // carries most of the orbital energy (short waves decay faster, so this
  // overestimates their contribution at depth: conservative for drag).
  decay_k_ = sea.PeakWavenumber();
  calm_ = sea.IsCalm();
  calm_height_ = 0.0;
  max_speed_ = current_.norm();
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
  UpdateMaxSpeed();
}

void SeaPatch::UpdateMaxSpeed() {
  // Largest |velocity| a Velocity() can return: the bilinear weights sum to
  // one, so no interpolated orbital velocity exceeds the nodes' largest; the
  // current adds at most its own speed. Rounded up by a part in a million.
  float m2 = 0.0f;
  for (size_t k = 0; k + 2 < vel_.size(); k += 3) {
    m2 = std::max(m2, vel_[k] * vel_[k] + vel_[k + 1] * vel_[k + 1] + vel_[k + 2] * vel_[k + 2]);
  }
  max_speed_ = (std::sqrt(static_cast<double>(m2)) + current_.norm()) * (1.0 + 1e-6);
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
  UpdateMaxSpeed();
}

bool SeaPatch::Covers(double x, double y, double r) const {
  if (calm_) return true;
  const double x1 = x0_ + h_ * (nx_ - 1), y1 = y0_ + h_ * (ny_ - 1);
  return x - r >= x0_ && x + r <= x1 && y - r >= y0_ && y + r <= y1;
}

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
