// Stewart platform kinematics: inverse/forward agreement, symmetry and the
// default geometry's stroke against seed 000 Table 1.
#include "motion/stewart.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "motion/platform_limits.h"
#include "math/units.h"

namespace cox::motion {
namespace {

constexpr double kDeg = M_PI / 180.0;

PlatformPose RandomPose(std::mt19937& rng, double scale) {
  const PlatformLimits lim;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d v;
  for (int i = 0; i < 6; ++i) v[i] = scale * lim.excursion[i] * u(rng);
  return FromVector(v);
}

// The neutral leg length by hand: a base joint at c + 12 deg (radius 0.8 m)
// meets the platform joint at c + 60 - 8 deg (radius 0.55 m), 0.75 m above:
// L^2 = h^2 + rb^2 + rp^2 - 2 rb rp cos(40 deg), L = 0.9116 m (the header's
// "neutral is 0.912 m"). neutral_length_m() is IK's own leg 0, so comparing
// the legs with it alone would be a tautology.
double HandNeutralLength(const StewartGeometry& g) {
  const double delta = 60.0 * cox::kPi / 180.0 - g.base_half_angle_rad - g.platform_half_angle_rad;
  return std::sqrt(g.neutral_height_m * g.neutral_height_m + g.base_radius_m * g.base_radius_m +
                   g.platform_radius_m * g.platform_radius_m -
                   2.0 * g.base_radius_m * g.platform_radius_m * std::cos(delta));
}

TEST(Stewart, NeutralPoseHasSixEqualLengthsMidStroke) {
  const StewartPlatform p{StewartGeometry{}};
  const ActuatorLengths l = p.InverseKinematics({});
  const double hand = HandNeutralLength(p.geometry());
  EXPECT_NEAR(hand, 0.9116, 1e-4);
  for (double v : l) EXPECT_NEAR(v, hand, 1e-12);
  EXPECT_NEAR(p.neutral_length_m(), hand, 1e-12);
  const StewartGeometry& g = p.geometry();
  EXPECT_NEAR(hand, 0.5 * (g.min_length_m + g.max_length_m), 0.02);
}

TEST(Stewart, InverseThenForwardKinematicsRoundTripsBelow1e9m) {
  const StewartPlatform p{StewartGeometry{}};
  std::mt19937 rng(4);
  int max_iter = 0;
  double worst_pos = 0, worst_ang = 0;
  for (int n = 0; n < 500; ++n) {
    const PlatformPose pose = RandomPose(rng, 1.0);
    const ActuatorLengths l = p.InverseKinematics(pose);
    const ForwardKinematicsResult fk = p.ForwardKinematics(l);
    ASSERT_TRUE(fk.converged) << "pose " << n << " residual " << fk.residual_m;
    const Vector6d d = ToVector(fk.pose) - ToVector(pose);
    worst_pos = std::max(worst_pos, d.head<3>().cwiseAbs().maxCoeff());
    worst_ang = std::max(worst_ang, d.tail<3>().cwiseAbs().maxCoeff());
    // Lengths of the recovered pose match to 1e-9 m too.
    const ActuatorLengths l2 = p.InverseKinematics(fk.pose);
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(l2[i], l[i], 1e-9);
    max_iter = std::max(max_iter, fk.iterations);
  }
  std::printf("FK from neutral: worst position error %.2e m, angle %.2e rad, <= %d iterations\n",
              worst_pos, worst_ang, max_iter);
  EXPECT_LT(worst_pos, 1e-9);
  EXPECT_LT(worst_ang, 1e-9);
  EXPECT_LE(max_iter, 10);
}

TEST(Stewart, ForwardKinematicsReportsNonConvergenceForImpossibleLengths) {
  const StewartPlatform p{StewartGeometry{}};
  ActuatorLengths l;
  l.fill(p.neutral_length_m());
  l[0] = 5.0;  // one leg 5 m long with the others at neutral: no such pose
  const ForwardKinematicsResult fk = p.ForwardKinematics(l, {}, 30);
  EXPECT_FALSE(fk.converged);
  EXPECT_GT(fk.residual_m, 1e-3);
}

TEST(Stewart, AnalyticJacobianMatchesFiniteDifferences) {
  const StewartPlatform p{StewartGeometry{}};
  std::mt19937 rng(9);
  const PlatformPose pose = RandomPose(rng, 0.8);
  const Eigen::Matrix<double, 6, 6> j = p.Jacobian(pose);
  const double h = 1e-6;
  for (int a = 0; a < 6; ++a) {
    Vector6d qp = ToVector(pose), qm = ToVector(pose);
    qp[a] += h;
    qm[a] -= h;
    const ActuatorLengths lp = p.InverseKinematics(FromVector(qp));
    const ActuatorLengths lm = p.InverseKinematics(FromVector(qm));
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(j(i, a), (lp[i] - lm[i]) / (2 * h), 1e-8);
  }
}

// The layout mirrors leg i onto leg 5 - i across the x-z plane.
TEST(Stewart, MirrorSymmetricPosesGivePairedLengths) {
  const StewartPlatform p{StewartGeometry{}};
  auto expect_paired = [&](const PlatformPose& a, const PlatformPose& b, const char* what) {
    const ActuatorLengths la = p.InverseKinematics(a), lb = p.InverseKinematics(b);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(la[i], lb[5 - i], 1e-12) << what << " leg " << i;
  };
  expect_paired({0, 0, 0, 10 * kDeg, 0, 0}, {0, 0, 0, -10 * kDeg, 0, 0}, "roll +-10 deg");
  expect_paired({0, 0.05, 0, 0, 0, 0}, {0, -0.05, 0, 0, 0, 0}, "sway +-0.05 m");
  expect_paired({0, 0, 0, 0, 0, 20 * kDeg}, {0, 0, 0, 0, 0, -20 * kDeg}, "yaw +-20 deg");
  // Poses in the mirror plane map onto themselves.
  expect_paired({0.05, 0, 0.03, 0, 12 * kDeg, 0}, {0.05, 0, 0.03, 0, 12 * kDeg, 0},
                "surge/heave/pitch");
  // A general pose and its mirror image (y, roll, yaw change sign).
  expect_paired({0.02, 0.03, -0.01, 5 * kDeg, 7 * kDeg, 9 * kDeg},
                {0.02, -0.03, -0.01, -5 * kDeg, 7 * kDeg, -9 * kDeg}, "general");
}

TEST(Stewart, HeaveUpLengthensAllLegsEqually) {
  const StewartPlatform p{StewartGeometry{}};
  const ActuatorLengths l = p.InverseKinematics({0, 0, 0.05, 0, 0, 0});
  for (double v : l) {
    EXPECT_GT(v, p.neutral_length_m());
    EXPECT_NEAR(v, l[0], 1e-12);
  }
}

TEST(Stewart, DefaultGeometryFitsTable1ExcursionsInsideTheStroke) {
  const StewartPlatform p{StewartGeometry{}};
  const PlatformLimits lim;
  // Every axis alone at +-its limit.
  for (int a = 0; a < kNumAxes; ++a) {
    for (double sgn : {-1.0, 1.0}) {
      Vector6d v = Vector6d::Zero();
      v[a] = sgn * lim.excursion[a];
      EXPECT_TRUE(p.Fits(FromVector(v))) << kAxisNames[a] << " at " << sgn << " x limit";
    }
  }
  // All 64 corners at half the limits together.
  for (int c = 0; c < 64; ++c) {
    Vector6d v;
    for (int a = 0; a < 6; ++a) v[a] = ((c >> a) & 1 ? 0.5 : -0.5) * lim.excursion[a];
    EXPECT_TRUE(p.Fits(FromVector(v))) << "corner " << c;
  }
}

TEST(Stewart, InvalidGeometryNamesTheField) {
  StewartGeometry g;
  g.max_length_m = g.min_length_m;
  try {
    StewartPlatform p(g);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("max_length_m:", 0), 0u) << e.what();
  }
  g = StewartGeometry{};
  g.neutral_height_m = 2.0;  // neutral legs ~2 m, beyond the 1.22 m stroke
  EXPECT_THROW(StewartPlatform{g}, std::invalid_argument);
}

}  // namespace
}  // namespace cox::motion
