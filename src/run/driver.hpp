// src/run/driver.hpp: the time loop of a run (`granudrag run`): advance the System from one
// point where it is read to the next, take the samples and snapshots into the RunWriter,
// check the run's health, write the checkpoints (the run file is its own checkpoint,
// src/io/run_writer.hpp) and honour a stop request with a last checkpoint. Owns no
// argument parsing, signals or display: the caller passes a schedule, a stop flag and a
// progress callback, and gets back how the run ended.
#pragma once
#include <functional>
#include <string>

#include "io/provenance.hpp"
#include "io/run_file.hpp"
#include "io/run_writer.hpp"
#include "sim/system.hpp"

namespace gd {

// When things happen, in steps of the run (the config's output.* and engine.max_overlap).
struct DriverSchedule {
  long total_steps = 0;       // the run ends at this step
  long sample_every = 100;    // > 0
  long snapshot_every = 0;    // 0: none
  long checkpoint_every = 0;  // 0: every checkpoint_seconds of wall time
  double checkpoint_seconds = 600;
  double max_overlap = 1.0;   // health_fault's limit
  long energy_every = 10;     // samples between energy-balance checks (and before each checkpoint)
  // Steps between progress calls; also the longest stretch System::advance() is given, so
  // the stop request and timed checkpoints are seen within it.
  long progress_every = 500;
};

struct DriverHooks {
  // Asked after every stretch; nonzero stops the run at a checkpoint, and the value is
  // returned in DriverResult::stop (the CLI's signal number).
  std::function<int()> stop_requested;
  // At every progress_every-th step and at the last.
  std::function<void(const System&)> progress;
};

struct DriverResult {
  enum class End { Complete, Stopped, Fault };
  End end = End::Complete;
  long step = 0;       // where the run ended
  long first_step = 0; // where this call began
  int stop = 0;        // stop_requested's value (End::Stopped)
  // End::Fault: the health diagnostic and where the file stands ("...; RUN keeps the last
  // good checkpoint (step S)" or "...; no checkpoint had been written"). Nothing is
  // written at a fault.
  std::string fault;
  RunStatus status;    // as last committed
};

// The run's record of one sample and one snapshot of a System.
Sample sample_of(const System& s);
Snapshot snapshot_of(const System& s);

class RunDriver {
 public:
  // `status` is what the file's /run will say (a resumed run's, or a new one's with its
  // identity and initial hash); `resumed`: the file already holds a checkpoint. A new run
  // records its starting state as the first sample (and snapshot) here.
  RunDriver(System& system, RunWriter& writer, RunStatus status, std::string config_toml, Provenance prov,
            bool resumed, const DriverSchedule& schedule);
  // Runs to schedule.total_steps, a stop request or a fault. A checkpoint that cannot be
  // written throws std::runtime_error saying which checkpoint the file still holds.
  DriverResult run(const DriverHooks& hooks = {});

 private:
  void checkpoint(bool complete);

  System& sys_;
  RunWriter& writer_;
  RunStatus st_;
  std::string config_toml_;
  Provenance prov_;
  DriverSchedule sch_;
  bool have_checkpoint_;
  long prev_checkpoint_step_;
  double wall_before_ = 0;
  double loop_start_ = 0, last_checkpoint_ = 0;  // steady-clock seconds
};

}  // namespace gd
