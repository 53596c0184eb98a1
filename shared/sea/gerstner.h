#pragma once
/// Sum-of-Gerstner-waves sea surface (Finch 2004; seed 001 eq. 5).
///
/// A particle at rest position (x0, y0) moves to
///   x = x0 - sum Q_i A_i d_ix sin(theta_i),  y = y0 - sum Q_i A_i d_iy sin(theta_i),
///   z = sum A_i cos(theta_i),  theta_i = k_i (d_i . (x0,y0)) - omega_i t + phi_i,
/// with k_i the WAVENUMBER (Finch's w_i), omega_i^2 = g k_i (deep water), and
/// Q_i the per-wave steepness scaled so sum Q_i k_i A_i <= 1 (no loops).
/// Height at a world point (x, y) therefore needs the horizontal displacement
/// inverted: find (x0, y0) whose particle lands on (x, y).

#include <Eigen/Core>
#include <vector>

#include "sea/sea_params.h"

namespace cox::sea {

/// One discretised wave; what the server and the renderer's shader both use.
struct WaveComponent {
  double amplitude_m{0.0};   ///< A_i
  double wavenumber{0.0};    ///< k_i (rad/m)
  double omega{0.0};         ///< omega_i (rad/s), omega^2 = g k
  double dir_x{1.0};         ///< unit propagation direction (world x)
  double dir_y{0.0};         ///< unit propagation direction (world y)
  double phase_rad{0.0};     ///< phi_i
  double q{0.0};             ///< Gerstner steepness factor Q_i (dimensionless, Q_i k_i A_i <= 1)
};

class Sea {
 public:
  /// Builds the components from params (explicit swell first, then the sea state).
  /// Throws std::invalid_argument for out-of-range values, naming the field.
  explicit Sea(const SeaParams& params = {});

  const SeaParams& params() const { return params_; }
  const std::vector<WaveComponent>& components() const { return waves_; }

  /// Displaced surface particle position for rest position (x0, y0) at time t.
  Eigen::Vector3d Displace(double x0, double y0, double t) const;

  /// Surface height z at world (x, y), time t, with the horizontal displacement
  /// inverted (fixed-point/Newton; error <= 1 cm for any steepness allowed).
  double Height(double x, double y, double t) const;

  /// Reference height from a tight Newton solve (1e-9 m); for tests.
  double HeightReference(double x, double y, double t) const;

  /// Water particle velocity (world, m/s) at world point p, time t: the orbital
  /// velocity decaying as exp(k_i z) below the surface, plus the current.
  /// Above the surface the surface value is used.
  Eigen::Vector3d ParticleVelocity(const Eigen::Vector3d& p, double t) const;

  /// Surface height and surface particle velocity (world, incl. current) at
  /// world (x, y), from one inversion: what the per-boat patch samples.
  void SurfaceSample(double x, double y, double t, double* height_m,
                     Eigen::Vector3d* velocity_mps) const;

  /// SurfaceSample warm-started from a guess of the rest-point offset x0 - x
  /// (m), e.g. a neighbouring point's; writes the solved offset back. Same
  /// accuracy as SurfaceSample, usually one pass instead of two (SeaPatch).
  void SurfaceSample(double x, double y, double t, double* height_m,
                     Eigen::Vector3d* velocity_mps, Eigen::Vector2d* rest_offset_m) const;

  /// Uniform current (world, m/s).
  Eigen::Vector3d Current() const;

  /// Time mean of the surface velocity at a fixed point (world, m/s): a
  /// Gerstner wave's particles orbit closed trochoids, carrying no mass, so a
  /// fixed point sees a return flow -1/2 k omega (Q A)^2 against each wave
  /// (the Eulerian mean of the trochoid; a real, irrotational sea has none -
  /// its particles drift with the waves instead). What a hull must not feel.
  Eigen::Vector3d SurfaceEulerianMean() const;

  /// Shortest wavelength among the components (inf for a calm sea).
  double MinWavelength() const;
  /// Wavenumber of the most energetic wave system (0 for a calm sea): the
  /// explicit swell with the largest amplitude, or the spectral peak
  /// omega_p^2/g of the sea state if its m0 exceeds that swell's A^2/2.
  double PeakWavenumber() const;
  bool IsCalm() const { return waves_.empty(); }

  /// Total Gerstner steepness S = sum Q_i k_i A_i (<= 1); the inversion's
  /// fixed-point contraction factor.
  double TotalSteepness() const { return steepness_; }
  /// Curvature scale of the surface for interpolation, |z_xx| + |z_yy| (1/m):
  /// sum A_i k_i^2 / (1 - min(S, 0.65))^2, the trochoid crest curvature summed
  /// over components as if every crest met, with the steepness factor capped
  /// (see gerstner.cpp). 0 for a calm sea. Used by SeaPatch for its spacing.
  double CurvatureBound() const { return curvature_; }
  /// Significant height and peak period the sea state resolved to (0 if none).
  double SeaStateHs() const { return hs_m_; }
  double SeaStateTp() const { return tp_s_; }

  /// Per-component constants of the hot loops (one 64-byte cache line each).
  struct Term {
    double kx, ky;      // k_i d_i (rad/m)
    double omega;       // omega_i (rad/s)
    double phase;       // phi_i
    double a;           // A_i
    double qax, qay;    // Q_i A_i d_i (m)
    double k;           // k_i
  };

 private:
  // One inversion result: rest position, height and surface orbital velocity.
  struct Solve {
    double x0, y0, z;
    double vx, vy, vz;
  };
  // polish: stop when the estimated polished-height error <= tol_m (else |residual| <= tol_m).
  template <bool kVelocity>
  // (gx, gy): initial guess of the rest-point offset x0 - x.
  Solve Invert(double x, double y, double t, double tol_m, int max_iter, bool polish,
               double gx = 0.0, double gy = 0.0) const;
  void Build();
  Eigen::Vector3d VelocityAt(double x0, double y0, double t, double depth_m) const;

  SeaParams params_;
  std::vector<WaveComponent> waves_;
  std::vector<Term> terms_;
  std::vector<double> kx_, ky_, om_, ph_;  // SoA copies for the vectorised phase/sincos loop
  double polish_c_{0.0};                   // polished-height error <= polish_c_ |step|^2 (1/m)
  double polish_cv_{0.0};                  // same for the velocity (1/(m s))
  double steepness_{0.0};
  double curvature_{0.0};
  double peak_k_{0.0};
  double min_lambda_m_{0.0};
  double hs_m_{0.0}, tp_s_{0.0};
};

}  // namespace cox::sea
