#include "sweep_choice.hpp"

namespace gd {

void SweepChoice::record(long steps, double seconds) {
  left_ -= steps;
  if (trying_) {
    steps_ += steps;
    seconds_ += seconds;
  }
  if (left_ > 0) return;
  if (!trying_) {  // time both again, the one running first
    trying_ = true;
    tried_ = 0;
    left_ = kTrial;
    return;
  }
  per_step_[current_ - 1] = seconds_ / double(steps_);
  steps_ = 0;
  seconds_ = 0.0;
  if (++tried_ < 2) {
    current_ = 3 - current_;
    left_ = kTrial;
    return;
  }
  current_ = per_step_[1] <= per_step_[0] ? 2 : 1;
  trying_ = false;
  left_ = kStay;
}

}  // namespace gd
