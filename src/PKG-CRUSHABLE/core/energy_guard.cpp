#include "energy_guard.h"

#include <cmath>

namespace crushable {

bool EnergyGuard::check(double relative_error)
{
  const double e = std::fabs(relative_error);
  if (!active() || !(e >= next_)) return !std::isfinite(e) && active();    // NaN: always said
  while (next_ <= e) {    // a jump over several thresholds is said once, with the largest passed
    passed_ = next_;
    next_ *= 2.0;
  }
  return true;
}

}    // namespace crushable
