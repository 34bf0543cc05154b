// src/sim/sweep_choice.hpp: how the fused inner steps run, chosen by their measured speed:
// one or two steps per sweep over the grains (kernels/two_step.hpp), and whether the
// state they write goes to memory past the caches (kick_kick_drift_rows()).
//
// Two steps per sweep halve the state's trips through memory: that pays once the state
// has left the caches (a million grains here), and costs a few per cent where it has not
// (the second sweep's window and the blocks at the threads' boundaries). Streamed stores
// save reading each line of the next state before it is overwritten, once the state lives
// in memory, and cost a third where the caches would have kept it (bench/RESULTS.md).
// Where the lines fall depends on the machine, the system and the thread count, so the
// variants offered are timed now and then and the fastest runs in between. All give the
// same trajectory to the bit: the choice changes the speed, never the results.
#pragma once
#include <vector>

namespace gd {

struct SweepVariant {
  int per_sweep = 1;    // fused steps per sweep: 1 or 2
  bool stream = false;  // the written state goes past the caches
  bool operator==(const SweepVariant&) const = default;
};

class SweepChoice {
 public:
  SweepChoice() { offer({{2, false}, {1, false}}); }
  // The variants to choose among, the first tried first; a new set starts a new round.
  void offer(const std::vector<SweepVariant>& variants);
  int choices() const { return int(variants_.size()); }
  // How the next inner steps run.
  const SweepVariant& current() const { return variants_[current_]; }
  // The last inner steps, `steps` of them as current(), took `seconds`.
  void record(long steps, double seconds);

 private:
  static constexpr long kTrial = 256;   // steps timed of each, in turn
  static constexpr long kStay = 8192;   // steps of the fastest before timing all again
  std::vector<SweepVariant> variants_;
  std::vector<double> per_step_;  // seconds per step of each, last timed
  int current_ = 0;
  bool trying_ = true;
  int tried_ = 0;       // trials finished in this round
  long left_ = kTrial;  // steps left in this trial or stay
  long steps_ = 0;      // steps and seconds of this trial
  double seconds_ = 0.0;
};

}  // namespace gd
