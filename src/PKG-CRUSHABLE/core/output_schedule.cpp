#include "output_schedule.h"

#include <cmath>
#include <cstdio>

namespace crushable {

namespace {
// a time within this fraction of the interval below a multiple counts as that multiple (round-off
// of the time summed over steps must not shift an output to the next step)
constexpr double kTimeTolerance = 1.0e-9;
}    // namespace

OutputSchedule OutputSchedule::every_steps(long n)
{
  OutputSchedule s;
  s.steps_ = n;
  return s;
}

OutputSchedule OutputSchedule::every_time(double interval)
{
  OutputSchedule s;
  s.interval_ = interval;
  s.next_ = interval;
  return s;
}

void OutputSchedule::start(double t)
{
  if (interval_ > 0.0) next_ = (std::floor(t / interval_ + kTimeTolerance) + 1.0) * interval_;
}

bool OutputSchedule::due(long step, double t)
{
  if (steps_ > 0) return step % steps_ == 0;
  if (interval_ <= 0.0 || t < next_ - kTimeTolerance * interval_) return false;
  start(t);
  return true;
}

std::string OutputSchedule::describe() const
{
  char text[64];
  if (steps_ > 0) std::snprintf(text, sizeof text, "every %ld steps", steps_);
  else if (interval_ > 0.0) std::snprintf(text, sizeof text, "every %g s", interval_);
  else std::snprintf(text, sizeof text, "never");
  return text;
}

}    // namespace crushable
