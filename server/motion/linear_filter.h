#pragma once
/// Low-order linear filters for the washout, discretised exactly.
///
/// Every washout channel is a strictly proper SISO transfer function of order
/// n <= 3 whose numerator is a power of s:
///
///     Y(s) / U(s) = gain * s^m / (s^n + c[n-1] s^(n-1) + ... + c[0]),   0 <= m < n.
///
/// (third-order high-pass of an acceleration, integrated twice: s / D3(s);
/// second-order high-pass of a rate, integrated once: s / D2(s); second-order
/// low-pass: w^2 / D2(s)). It is realised in controllable canonical form with
/// states z = (z, z', z''), so the output and every derivative of z (position,
/// velocity and acceleration of a translational channel) are plain states.
///
/// Discretisation: exact zero-order hold, Phi = exp(A dt), Gamma = int exp(A t) B.
/// Why: the physics hands over one sample per step (held over the step), the
/// map is exact at the samples for any dt, and a stable continuous pole
/// lambda maps to exp(lambda dt) inside the unit circle for every dt > 0, so
/// it is stable from 1 kHz to 60 Hz and beyond without frequency warping
/// (Tustin is stable too but warps the corner frequencies, and a high-pass
/// followed by separate integrators lets rounding drift the position; here
/// the integrations sit inside the one filter, so its zero DC gain holds).

#include <Eigen/Core>
#include <array>

namespace cox::motion {

/// A continuous filter Y/U = gain * s^num_power / (s^order + den[order-1] s^(order-1) + ...).
struct FilterSpec {
  int order{2};                        ///< n, 1..3
  std::array<double, 3> den{0, 0, 0};  ///< c[0..n-1], lowest power first
  int num_power{0};                    ///< m, 0 <= m < n
  double gain{1.0};
};

/// Translational channel: third-order high-pass (2nd order zeta, wn times 1st
/// order wb) of an acceleration, integrated twice to a position:
/// s / ((s^2 + 2 zeta wn s + wn^2)(s + wb)). Rates in rad/s.
FilterSpec TranslationalWashoutSpec(double zeta, double wn_radps, double wb_radps);
/// Rotational channel: second-order high-pass (zeta, wn) of an attitude rate,
/// optionally times a first-order high-pass wb (wb = 0: none), integrated once
/// to an angle.
FilterSpec RotationalWashoutSpec(double zeta, double wn_radps, double wb_radps);
/// Second-order low-pass with unit DC gain: wn^2 / (s^2 + 2 zeta wn s + wn^2).
FilterSpec LowPass2Spec(double zeta, double wn_radps);

/// The states of one filter (plain value; zero = at rest).
struct FilterState {
  std::array<double, 3> z{0, 0, 0};  ///< z, z', z'' of the canonical form
};

/// A FilterSpec discretised for one step length. Cheap to copy, no allocation.
class DiscreteFilter {
 public:
  DiscreteFilter() = default;
  /// Throws std::invalid_argument for order outside 1..3, m >= n or dt <= 0.
  DiscreteFilter(const FilterSpec& spec, double dt_s);

  /// Advances the state by dt with u held over the step; returns the output y.
  double Step(FilterState& s, double u) const;
  /// Output y = gain * z^(m) for the current state.
  double Output(const FilterState& s) const { return spec_.gain * s.z[spec_.num_power]; }
  /// k-th derivative of z (k <= order; k == order uses the input u of the last step).
  double Derivative(const FilterState& s, int k, double u) const;
  double dt_s() const { return dt_s_; }
  const FilterSpec& spec() const { return spec_; }

 private:
  FilterSpec spec_{};
  double dt_s_{0.0};
  Eigen::Matrix3d phi_{Eigen::Matrix3d::Identity()};
  Eigen::Vector3d gamma_{Eigen::Vector3d::Zero()};
};

/// exp(M) of a small dense matrix by scaling and squaring with a 12-term Taylor
/// series (exposed for the tests).
Eigen::Matrix4d MatrixExp(const Eigen::Matrix4d& m);

}  // namespace cox::motion
