#include "motion/linear_filter.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cox::motion {

FilterSpec TranslationalWashoutSpec(double zeta, double wn, double wb) {
  // (s^2 + 2 zeta wn s + wn^2)(s + wb) expanded.
  FilterSpec f;
  f.order = 3;
  f.den = {wn * wn * wb, wn * wn + 2.0 * zeta * wn * wb, 2.0 * zeta * wn + wb};
  f.num_power = 1;  // s^3 / D3 (high-pass) times 1/s^2 (double integration)
  f.gain = 1.0;
  return f;
}

FilterSpec RotationalWashoutSpec(double zeta, double wn, double wb) {
  FilterSpec f;
  if (wb > 0.0) {
    f.order = 3;
    f.den = {wn * wn * wb, wn * wn + 2.0 * zeta * wn * wb, 2.0 * zeta * wn + wb};
    f.num_power = 2;  // s^3 / D3 times 1/s
  } else {
    f.order = 2;
    f.den = {wn * wn, 2.0 * zeta * wn, 0.0};
    f.num_power = 1;  // s^2 / D2 times 1/s
  }
  f.gain = 1.0;
  return f;
}

FilterSpec LowPass2Spec(double zeta, double wn) {
  FilterSpec f;
  f.order = 2;
  f.den = {wn * wn, 2.0 * zeta * wn, 0.0};
  f.num_power = 0;
  f.gain = wn * wn;  // unit DC gain
  return f;
}

Eigen::Matrix4d MatrixExp(const Eigen::Matrix4d& m) {
  // Scale so the norm is <= 0.5: then 12 Taylor terms leave an error below
  // 0.5^13 / 13! ~ 1e-14, i.e. double precision.
  const double norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix4d a = m / std::ldexp(1.0, squarings);
  Eigen::Matrix4d term = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d sum = Eigen::Matrix4d::Identity();
  for (int k = 1; k <= 12; ++k) {
    term = term * a / static_cast<double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

DiscreteFilter::DiscreteFilter(const FilterSpec& spec, double dt_s) : spec_(spec), dt_s_(dt_s) {
  const int n = spec.order;
  if (n < 1 || n > 3) throw std::invalid_argument("filter order must be 1..3");
  if (spec.num_power < 0 || spec.num_power >= n) {
    throw std::invalid_argument("filter numerator power must be < order");
  }
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("dt must be > 0");

  // Augmented matrix [A B; 0 0] * dt; its exponential holds Phi and Gamma.
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (int i = 0; i + 1 < n; ++i) m(i, i + 1) = 1.0;  // z_i' = z_{i+1}
  for (int k = 0; k < n; ++k) m(n - 1, k) = -spec.den[k];
  m(n - 1, 3) = 1.0;  // input enters the highest derivative
  const Eigen::Matrix4d e = MatrixExp(m * dt_s);
  phi_ = e.topLeftCorner<3, 3>();
  gamma_ = e.block<3, 1>(0, 3);
  // Unused states (n < 3) stay exactly zero: identity rows from exp(0), zero gamma.
}

double DiscreteFilter::Step(FilterState& s, double u) const {
  const Eigen::Vector3d z(s.z[0], s.z[1], s.z[2]);
  const Eigen::Vector3d next = phi_ * z + gamma_ * u;
  s.z = {next[0], next[1], next[2]};
  return Output(s);
}

double DiscreteFilter::Derivative(const FilterState& s, int k, double u) const {
  const int n = spec_.order;
  if (k < n) return s.z[k];
  double v = u;
  for (int i = 0; i < n; ++i) v -= spec_.den[i] * s.z[i];
  return v;
}

}  // namespace cox::motion
