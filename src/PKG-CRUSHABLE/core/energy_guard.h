// When a run's relative energy balance error deserves a word: first when |error| passes the bound,
// then each time it has doubled again (bound, 2 bound, 4 bound, ...), so that a drifting run is
// told as it drifts and a run that stays bad is not told every step.
#pragma once

namespace crushable {

class EnergyGuard {
 public:
  explicit EnergyGuard(double bound = 0.01) : bound_(bound), next_(bound) {}
  bool active() const { return bound_ > 0.0; }
  double bound() const { return bound_; }
  // True when |relative_error| has passed the next threshold; passed() is then the largest
  // threshold it has passed.
  bool check(double relative_error);
  double passed() const { return passed_; }

 private:
  double bound_, next_, passed_ = 0.0;
};

}    // namespace crushable
