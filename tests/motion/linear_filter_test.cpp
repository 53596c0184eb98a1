// The exactly discretised washout filters: exact at the samples, stable at
// any step, with the DC behaviour each channel relies on.
#include "motion/linear_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cox::motion {
namespace {

TEST(LinearFilter, MatrixExpMatchesClosedForms) {
  // exp of a rotation generator is a rotation; exp of a nilpotent is 1 + N.
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 1) = -2.5;
  m(1, 0) = 2.5;
  const Eigen::Matrix4d e = MatrixExp(m);
  EXPECT_NEAR(e(0, 0), std::cos(2.5), 1e-13);
  EXPECT_NEAR(e(1, 0), std::sin(2.5), 1e-13);
  Eigen::Matrix4d n = Eigen::Matrix4d::Zero();
  n(2, 3) = 7.0;
  EXPECT_NEAR((MatrixExp(n) - (Eigen::Matrix4d::Identity() + n)).norm(), 0.0, 1e-13);
  // Large norms go through the squarings.
  Eigen::Matrix4d d = Eigen::Matrix4d::Zero();
  d.diagonal() << -40.0, -3.0, 1.0, 0.0;
  EXPECT_NEAR(MatrixExp(d)(0, 0), std::exp(-40.0), 1e-25);
  EXPECT_NEAR(MatrixExp(d)(2, 2), std::exp(1.0), 1e-13);
}

TEST(LinearFilter, LowPassStepMatchesTheAnalyticResponseAtTheSamples) {
  // Critically damped: y(t) = 1 - (1 + w t) e^{-w t} for a unit step.
  const double w = 5.0;
  for (double dt : {1e-3, 1.0 / 60, 0.2}) {
    const DiscreteFilter f(LowPass2Spec(1.0, w), dt);
    FilterState s;
    for (int k = 1; k <= static_cast<int>(2.0 / dt); ++k) {
      const double y = f.Step(s, 1.0), t = k * dt;
      ASSERT_NEAR(y, 1.0 - (1.0 + w * t) * std::exp(-w * t), 1e-12) << "dt " << dt;
    }
  }
}

TEST(LinearFilter, TranslationalChainReturnsToZeroAndGivesAllDerivatives) {
  const DiscreteFilter f(TranslationalWashoutSpec(1.0, 4.0, 1.0), 0.01);
  FilterState s;
  double x = 0, v = 0, a = 0;
  for (int k = 1; k <= 2000; ++k) {
    x = f.Step(s, 2.0);
    v = f.Derivative(s, 2, 2.0);
    a = f.Derivative(s, 3, 2.0);
    if (k == 70) {
      // x(t) = 2/9 e^-t - 2/9 e^-4t - 2/3 t e^-4t (partial fractions of 2 / ((s+4)^2 (s+1)))
      const double t = 0.7;
      EXPECT_NEAR(
          x, 2.0 / 9 * std::exp(-t) - 2.0 / 9 * std::exp(-4 * t) - 2.0 / 3 * t * std::exp(-4 * t),
          1e-12);
    }
  }
  EXPECT_NEAR(x, 0.0, 1e-8);
  EXPECT_NEAR(v, 0.0, 1e-8);
  EXPECT_NEAR(a, 0.0, 1e-8);
}

TEST(LinearFilter, StableForEveryStepFrom1msTo1s) {
  for (double dt : {1e-3, 1.0 / 240, 1.0 / 60, 0.1, 1.0}) {
    for (const FilterSpec& spec : {TranslationalWashoutSpec(0.5, 8.0, 2.0),
                                   RotationalWashoutSpec(0.7, 1.0, 0.3), LowPass2Spec(1.0, 50.0)}) {
      const DiscreteFilter f(spec, dt);
      FilterState s;
      f.Step(s, 1e3);  // an impulse-like kick, then nothing
      double y = 0;
      for (int k = 0; k < static_cast<int>(200.0 / dt) && k < 200000; ++k) y = f.Step(s, 0.0);
      EXPECT_LT(std::abs(y), 1e-6) << "dt " << dt;
    }
  }
}

TEST(LinearFilter, RejectsBadSpecs) {
  FilterSpec bad = LowPass2Spec(1.0, 1.0);
  bad.num_power = 2;
  EXPECT_THROW(DiscreteFilter(bad, 0.01), std::invalid_argument);
  EXPECT_THROW(DiscreteFilter(LowPass2Spec(1.0, 1.0), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace cox::motion
