// Engine and steering curves (seed 000 Table 2): interpolation, clamping,
// and refusing curves that would make the engine model undefined.

#include "math/piecewise_linear.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cox {
namespace {

const PiecewiseLinear kTorque({{500, 50}, {2000, 300}, {5000, 500}, {7000, 200}});

TEST(PiecewiseLinear, InterpolatesBetweenPoints) {
  EXPECT_DOUBLE_EQ(kTorque(2000), 300.0);
  EXPECT_DOUBLE_EQ(kTorque(3500), 400.0);
  EXPECT_DOUBLE_EQ(kTorque(6000), 350.0);
}

TEST(PiecewiseLinear, HoldsTheEndValuesOutside) {
  EXPECT_DOUBLE_EQ(kTorque(0), 50.0);
  EXPECT_DOUBLE_EQ(kTorque(-1e9), 50.0);
  EXPECT_DOUBLE_EQ(kTorque(9000), 200.0);
  EXPECT_DOUBLE_EQ(kTorque(std::numeric_limits<double>::infinity()), 200.0);
}

TEST(PiecewiseLinear, NanInGivesNanOutInsteadOfReadingPastTheEnd) {
  EXPECT_TRUE(std::isnan(kTorque(std::nan(""))));
}

TEST(PiecewiseLinear, SinglePointIsConstant) {
  const PiecewiseLinear c({{1.0, 4.0}});
  EXPECT_DOUBLE_EQ(c(-3), 4.0);
  EXPECT_DOUBLE_EQ(c(1), 4.0);
  EXPECT_DOUBLE_EQ(c(8), 4.0);
}

TEST(PiecewiseLinear, RefusesBadPoints) {
  EXPECT_THROW(PiecewiseLinear(std::vector<std::pair<double, double>>{}), std::invalid_argument);
  EXPECT_THROW(PiecewiseLinear({{0, 1}, {0, 2}}), std::invalid_argument);
  EXPECT_THROW(PiecewiseLinear({{1, 1}, {0, 2}}), std::invalid_argument);
  EXPECT_THROW(PiecewiseLinear({{std::nan(""), 1}}), std::invalid_argument);
  EXPECT_THROW(PiecewiseLinear({{0, 1}, {1, std::numeric_limits<double>::infinity()}}),
               std::invalid_argument);
}

TEST(PiecewiseLinear, EmptyDefaultIsZero) {
  EXPECT_TRUE(PiecewiseLinear().empty());
  EXPECT_DOUBLE_EQ(PiecewiseLinear()(3.0), 0.0);
}

}  // namespace
}  // namespace cox
