// The one submerged-fraction law (physics/submerged_fraction.h, seed 000
// eq. 2's V over the cell) against values worked by hand for a 0.1 m cube.
#include <gtest/gtest.h>

#include "physics/submerged_fraction.h"

namespace cox::physics {
namespace {

TEST(SubmergedFraction, ACubeAboveBelowAndHalfInByHand) {
  const double inv_s = 1.0 / 0.1;
  EXPECT_EQ(SubmergedFraction(-0.2, inv_s), 0.0);     // high and dry
  EXPECT_EQ(SubmergedFraction(-0.05, inv_s), 0.0);    // bottom face on the surface
  EXPECT_DOUBLE_EQ(SubmergedFraction(-0.025, inv_s), 0.25);
  EXPECT_EQ(SubmergedFraction(0.0, inv_s), 0.5);      // the water line through the centre
  EXPECT_DOUBLE_EQ(SubmergedFraction(0.025, inv_s), 0.75);
  EXPECT_EQ(SubmergedFraction(0.05, inv_s), 1.0);     // top face on the surface
  EXPECT_EQ(SubmergedFraction(3.0, inv_s), 1.0);      // deep
  // Another cell height: a 0.4 m slice with its centre 0.1 m under: 0.1 / 0.4 + 0.5.
  EXPECT_DOUBLE_EQ(SubmergedFraction(0.1, 1.0 / 0.4), 0.75);
}

}  // namespace
}  // namespace cox::physics
