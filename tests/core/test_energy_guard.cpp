// EnergyGuard: a word when the balance error first passes its bound, then at each doubling.
#include "core/energy_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using crushable::EnergyGuard;

TEST(EnergyGuard, SaysTheBoundThenEachDoubling)
{
  EnergyGuard g(0.01);
  std::vector<double> said;
  for (double e = 0.0; e < 0.1; e += 0.001)
    if (g.check(-e)) said.push_back(g.passed());
  ASSERT_EQ(said.size(), 4u);    // 1%, 2%, 4%, 8%
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(said[k], 0.01 * std::pow(2.0, k));
}

TEST(EnergyGuard, AJumpOverSeveralThresholdsIsSaidOnce)
{
  EnergyGuard g(0.01);
  EXPECT_FALSE(g.check(0.005));
  EXPECT_TRUE(g.check(0.05));    // past 1%, 2% and 4% at once: said as past 4%
  EXPECT_DOUBLE_EQ(g.passed(), 0.04);
  EXPECT_FALSE(g.check(0.07));
  EXPECT_TRUE(g.check(0.09));    // 8%
  EXPECT_FALSE(g.check(0.02));   // coming back says nothing
}

TEST(EnergyGuard, OffSaysNothingAndNaNIsAlwaysSaid)
{
  EnergyGuard off(0.0);
  EXPECT_FALSE(off.check(10.0));
  EnergyGuard g(0.01);
  EXPECT_TRUE(g.check(std::numeric_limits<double>::quiet_NaN()));
}
