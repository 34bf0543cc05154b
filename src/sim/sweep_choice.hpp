// src/sim/sweep_choice.hpp: one or two fused steps per sweep over the grains
// (kernels/two_step.hpp), chosen by their measured speed.
//
// Two steps per sweep halve the state's trips through memory: that pays once the state
// has left the caches (a million grains here), and costs a few per cent where it has not
// (the second sweep's window and the blocks at the threads' boundaries; bench/RESULTS.md).
// Where the line falls depends on the machine, the system and the thread count, so both
// are timed now and then and the faster one runs in between. Both give the same
// trajectory to the bit: the choice changes the speed, never the results.
#pragma once

namespace gd {

class SweepChoice {
 public:
  // Steps per sweep for the next inner steps: 1 or 2.
  int steps_per_sweep() const { return current_; }
  // The last inner steps, `steps` of them at steps_per_sweep(), took `seconds`.
  void record(long steps, double seconds);

 private:
  static constexpr long kTrial = 256;   // steps timed of each, in turn
  static constexpr long kStay = 8192;   // steps of the faster one before timing both again
  int current_ = 2;
  bool trying_ = true;
  int tried_ = 0;          // trials finished in this round
  long left_ = kTrial;     // steps left in this trial or stay
  long steps_ = 0;         // steps and seconds of this trial
  double seconds_ = 0.0;
  double per_step_[2] = {0.0, 0.0};  // seconds per step of 1 and 2 per sweep, last timed
};

}  // namespace gd
