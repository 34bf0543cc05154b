#include "sweep_choice.hpp"

#include <algorithm>

namespace gd {

void SweepChoice::offer(const std::vector<SweepVariant>& variants) {
  if (variants == variants_) return;
  variants_ = variants;
  per_step_.assign(variants.size(), 0.0);
  current_ = 0;
  trying_ = true;
  tried_ = 0;
  left_ = kTrial;
  steps_ = 0;
  seconds_ = 0.0;
}

void SweepChoice::record(long steps, double seconds) {
  if (choices() < 2) return;
  left_ -= steps;
  if (trying_) {
    steps_ += steps;
    seconds_ += seconds;
  }
  if (left_ > 0) return;
  if (!trying_) {  // time all again, the one running first
    trying_ = true;
    tried_ = 0;
    left_ = kTrial;
    return;
  }
  per_step_[current_] = seconds_ / double(steps_);
  steps_ = 0;
  seconds_ = 0.0;
  if (++tried_ < choices()) {
    current_ = (current_ + 1) % choices();
    left_ = kTrial;
    return;
  }
  current_ = int(std::min_element(per_step_.begin(), per_step_.end()) - per_step_.begin());
  trying_ = false;
  left_ = kStay;
}

}  // namespace gd
