// OutputSchedule: outputs every N steps, or at the first step at or past each multiple of a time
// interval, whatever the (changing) time step.
#include "core/output_schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using crushable::OutputSchedule;

TEST(OutputSchedule, EveryNSteps)
{
  auto s = OutputSchedule::every_steps(10);
  std::vector<long> due;
  for (long step = 1; step <= 35; ++step)
    if (s.due(step, 1e-7 * step)) due.push_back(step);
  EXPECT_EQ(due, (std::vector<long>{10, 20, 30}));
  EXPECT_EQ(s.describe(), "every 10 steps");
}

TEST(OutputSchedule, ByTimeComesAtTheFirstStepPastEachMultiple)
{
  // random steps of 0.1-0.3 us, output every 1 us over 100 us: one output per multiple, at the first
  // step whose time reaches it
  const double T = 1e-6;
  auto s = OutputSchedule::every_time(T);
  s.start(0.0);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> dt(1e-7, 3e-7);
  double t = 0.0;
  int outputs = 0;
  for (long step = 1; t < 100e-6; ++step) {
    const double before = t;
    t += dt(random);
    const bool crossed = std::floor(t / T + 1e-9) > std::floor(before / T + 1e-9);
    EXPECT_EQ(s.due(step, t), crossed) << "step " << step << " t " << t;
    outputs += crossed;
  }
  EXPECT_EQ(outputs, static_cast<int>(std::floor(t / T + 1e-9)));
  EXPECT_EQ(s.describe(), "every 1e-06 s");
}

TEST(OutputSchedule, ByTimeTakesAMultipleReachedWithRoundOff)
{
  // 10 steps of 0.1 us sum to 0.9999999999999999 us: that is the 1 us output, not the next step's
  auto s = OutputSchedule::every_time(1e-6);
  s.start(0.0);
  double t = 0.0;
  long first = 0;
  for (long step = 1; step <= 20 && first == 0; ++step) {
    t += 1e-7;
    if (s.due(step, t)) first = step;
  }
  EXPECT_EQ(first, 10);
}

TEST(OutputSchedule, ByTimeAfterARestartGoesOnFromItsTime)
{
  // a run that starts at 2.5 us (a restart, or a second run): the next output comes at 3 us
  auto s = OutputSchedule::every_time(1e-6);
  s.start(2.5e-6);
  EXPECT_FALSE(s.due(1, 2.9e-6));
  EXPECT_TRUE(s.due(2, 3.05e-6));
  EXPECT_FALSE(s.due(3, 3.9e-6));
  // a step over two multiples writes once
  EXPECT_TRUE(s.due(4, 6.2e-6));
  EXPECT_FALSE(s.due(5, 6.9e-6));
  EXPECT_TRUE(s.due(6, 7.0e-6));
}

TEST(OutputSchedule, DefaultIsNeverDue)
{
  OutputSchedule s;
  EXPECT_FALSE(s.periodic());
  for (long step = 0; step < 100; ++step) EXPECT_FALSE(s.due(step, 1e-6 * step));
  EXPECT_EQ(s.describe(), "never");
}
