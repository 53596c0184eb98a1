#pragma once
/// A per-boat, per-step sample of the sea on a small world-aligned grid around
/// the boat, so each cube reads height and particle velocity by bilinear
/// interpolation instead of its own inverted 16-wave query. Grid spacing is
/// chosen from the waves' curvature (Sea::CurvatureBound(), dominated by the
/// shortest waves) so interpolation error stays <= 1 cm; docs/sea.md.

#include <Eigen/Core>
#include <vector>

#include "sea/gerstner.h"

namespace cox::sea {

class SeaPatch {
 public:
  /// Samples `sea` at time t over the square of half-width `half_extent_m`
  /// around (cx, cy). Reuses its buffers: no allocation once warmed up.
  /// max_spacing_m caps the grid spacing (it is shortened for short waves,
  /// never below 0.05 m; at most 1024 nodes a side). Nodes are warm-started
  /// from their neighbour, so results depend on (sea, t, cx, cy, extent) only.
  void Sample(const Sea& sea, double t, double cx, double cy, double half_extent_m,
              double max_spacing_m = 0.5);

  /// Linear blend in time of two patches sampled on the same grid (same sea,
  /// centre, extent and spacing cap at two times): this = a + alpha (b - a).
  /// Throws std::invalid_argument if the grids differ. No allocation once warm.
  void Blend(const SeaPatch& a, const SeaPatch& b, double alpha);
  /// True when the square of half-width r around (x, y) lies inside the patch
  /// (always true for a calm sea, which has no grid).
  bool Covers(double x, double y, double r) const;

  /// Interpolated surface height at world (x, y); clamps to the patch edge.
  double Height(double x, double y) const;
  /// Interpolated surface height and surface particle velocity (incl. current,
  /// without the Gerstner surface's Eulerian return flow, Sea::SurfaceEulerianMean()).
  void Lookup(double x, double y, double* height_m, Eigen::Vector3d* velocity_mps) const;
  /// Lookup() and the surface slope (dh/dx, dh/dy) of the interpolated surface.
  void Lookup(double x, double y, double* height_m, Eigen::Vector3d* velocity_mps, double* slope_x,
              double* slope_y) const;
  /// Effective decay wavenumber for the velocity below the surface: v(z) = v_s exp(k d),
  /// d <= 0 the depth below the surface (rad/m; Sea::PeakWavenumber(), 0 when calm).
  double DecayWavenumber() const { return decay_k_; }

  /// The uniform current included in Lookup()'s velocity (world, m/s).
  const Eigen::Vector3d& Current() const { return current_; }

  double spacing() const { return h_; }
  int points() const { return nx_ * ny_; }

 private:
  double x0_{0}, y0_{0}, h_{1}, inv_h_{1}, decay_k_{0};
  int nx_{0}, ny_{0};
  bool calm_{true};
  double calm_height_{0};
  Eigen::Vector3d current_{0, 0, 0};
  Eigen::Vector3d mean_flow_{0, 0, 0};
  std::vector<float> z_;      // heights (row-major, ny_ rows of nx_)
  std::vector<float> vel_;    // 3 floats per point
};

}  // namespace cox::sea
