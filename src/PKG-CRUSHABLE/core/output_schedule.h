// When a periodic output is due: every N steps, or each time the simulated time passes a multiple
// of an interval T. The time step may change from step to step (fix crushable/tet dt/safety sets
// it from the stable step), so an output every N steps does not say when in time it comes; an
// output by time does, whatever the step.
#pragma once

#include <string>

namespace crushable {

class OutputSchedule {
 public:
  OutputSchedule() = default;    // never due
  static OutputSchedule every_steps(long n);
  static OutputSchedule every_time(double interval);

  bool periodic() const { return steps_ > 0 || interval_ > 0.0; }
  // At the start of a run at time t: the next output by time comes at the first multiple of T after t.
  void start(double t);
  // At the end of each step, with the step's number and its time: true when an output is due.
  bool due(long step, double t);
  // "every 1000 steps", "every 1e-05 s", "never"
  std::string describe() const;

 private:
  long steps_ = 0;
  double interval_ = 0.0;
  double next_ = 0.0;    // time of the next output by time
};

}    // namespace crushable
