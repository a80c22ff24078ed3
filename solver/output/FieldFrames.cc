#include "solver/output/FieldFrames.hh"

#include <cmath>

namespace compax {

bool FieldFrames::due(double t, bool last)
{
  if (every_ > 0) {
    const bool now = ++sinceFrame_ >= every_ || last;
    if (now) sinceFrame_ = 0;
    return now;
  }
  // Intervals passed at t. The relative slack makes a state at k t_end / N in round-off (an adaptive
  // step that lands on the interval's end) count as having passed it.
  const long passed = tEnd_ > 0.0 ? (long)std::floor(t / tEnd_ * frames_ * (1.0 + 1e-12)) : 0;
  const bool now = passed > lastInterval_ || last;
  if (passed > lastInterval_) lastInterval_ = passed;
  return now;
}

}  // namespace compax
