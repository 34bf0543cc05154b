#include "cli/run_command.hpp"

#include <algorithm>
#include <fmt/core.h>

#include <csignal>
#include <optional>

#include "cli/common.hpp"
#include "run/driver.hpp"
#include "io/h5.hpp"
#include "config/keys.hpp"
#include "io/pack_file.hpp"
#include "cli/progress.hpp"
#include "io/run_file.hpp"
#include "io/run_writer.hpp"
#include "kernels/state_hash.hpp"
#include "io/xdmf.hpp"

namespace gd {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// SIGINT / SIGTERM ask the loop to checkpoint and stop; restored on scope exit.
struct StopSignals {
  struct sigaction old_int {}, old_term {};
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

constexpr double kCheckpointSeconds = 600;  // output.checkpoint_every = 0
constexpr long kEnergySamples = 10;         // samples between energy-balance checks
constexpr long kProgressEvery = 500;        // steps between progress-line updates

// A resumed run must be the same run: only the keys of role `resume` may change (keys.cpp:
// its length, thread count and checkpoint interval, and the packing's keys, which no
// longer matter).
void check_same_run(const Config& stored, const Config& c, const std::string& path) {
  for (const std::string& key : differing_keys(stored, c)) {
    if (key_has_role(key, role::resume)) continue;
    throw ConfigError(fmt::format("{}: key '{}': differs from the run being resumed ({}); "
                                  "a resumed run must keep its physics and output settings",
                                  c.source, key, path));
  }
}

RunStatus initial_status(const Config& c, long n, int threads) {
  RunStatus st;
  st.phi = c.system.phi;
  st.diameter = c.system.intruder_diameter;
  st.force = c.drive.force;
  st.n = n;
  st.threads = threads;
  return st;
}

}  // namespace

int run_command(const Config& c, const RunOptions& o, int argc, char** argv) {
  StopSignals signals;  // from the start: a signal during set-up stops at the first step
  const int threads = apply_threads(c);
  Provenance prov = current_provenance(threads, argc, argv);
  prov.inputs.emplace_back(c.source, file_hash(c.source));
  RunWriter writer(o.output, o.force ? Overwrite::Allow : Overwrite::Refuse, o.resume);
  const EngineParams p = c.engine_params();
  const long total = c.total_steps();
  std::string config_toml = c.to_toml();

  std::optional<System> sys;
  RunStatus st;
  if (o.resume) {
    const RunRecord prev = read_run(o.output);
    const Config stored = parse_stored_config(prev.config_toml, o.output + ":/parameters/config");
    check_same_run(stored, c, o.output);
    sys.emplace(p, read_restart(o.output));
    st = prev.status;
    prov.inputs.emplace_back(o.output + " (resumed at step " + std::to_string(sys->steps()) + ")", "");
    fmt::print("granudrag run: resuming {} at step {} of {} ({} threads)\n", o.output, sys->steps(),
               total, threads);
    if (sys->steps() == total && st.complete) {
      fmt::print("{} is complete: nothing to do (raise run.steps to extend it)\n", o.output);
      return 0;
    }
    if (sys->steps() > total)
      throw ConfigError(fmt::format("{}: key 'run.steps': the run being resumed is already at step {}",
                                    c.source, sys->steps()));
  } else {
    Packing pk = starting_packing(c, prov);
    fmt::print("granudrag run ({}): phi = {}, D = {}, F_ex = {}, {} steps of dt = {}, {} threads\n",
               c.source, c.system.phi, c.system.intruder_diameter, c.drive.force, total, c.run.dt,
               threads);
    print_packing_report(pk);
    warn_if_unconverged(pk);
    sys.emplace(p, std::move(pk.grains), pk.intruder);
    st = initial_status(c, long(sys->grains().size()), threads);
    st.initial_hash = hash_hex(sys->hash());  // what `granudrag verify` rebuilds first
    st.force_path = kForcePath;  // the driver records the starting state as the first sample
  }
  st.threads = threads;

  DriverSchedule schedule;
  schedule.total_steps = total;
  schedule.sample_every = c.output.sample_every;
  schedule.snapshot_every = c.output.snapshot_every;
  schedule.checkpoint_every = c.output.checkpoint_every;
  schedule.checkpoint_seconds = kCheckpointSeconds;
  schedule.max_overlap = c.engine.max_overlap;
  schedule.energy_every = kEnergySamples;
  schedule.progress_every = kProgressEvery;
  RunDriver driver(*sys, writer, st, config_toml, prov, o.resume, schedule);

  Progress bar("run", total);
  bar.update(sys->steps());  // the origin of the rate and ETA
  double x_prev = sys->intruder_unwrapped_x(), t_prev = sys->time(), v_recent = 0;
  DriverHooks hooks;
  hooks.stop_requested = [] { return int(g_stop_signal); };
  hooks.progress = [&](const System& s) {
    const double t = s.time(), x = s.intruder_unwrapped_x();
    if (t > t_prev) v_recent = (x - x_prev) / (t - t_prev);
    if (s.steps() % 5000 == 0) x_prev = x, t_prev = t;
    bar.update(s.steps(), fmt::format("V {:+.4f}", v_recent));
  };
  DriverResult result;
  try {
    result = driver.run(hooks);
  } catch (...) {
    bar.finish();
    throw;
  }
  bar.finish();
  if (result.end == DriverResult::End::Fault) throw NumericalFault(result.fault);
  if (result.end == DriverResult::End::Stopped) {
    const int sig = result.stop;
    fmt::print(stderr, "granudrag: stopped by {} at step {}; checkpoint written to {}; continue with "
                       "--resume\n", sig == SIGINT ? "SIGINT" : "SIGTERM", result.step, o.output);
    return 128 + sig;
  }
  st = result.status;
  const long first_step = result.first_step;
  // The snapshots for ParaView / VisIt: RUN.xdmf points into the run file.
  if (c.output.snapshot_every > 0) write_xdmf(o.output, Overwrite::Allow);
  const double run_steps = double(std::max(1L, total - first_step));
  fmt::print("time loop: {:.2f} s, {:.0f} steps/s, {} list rebuilds, {:.0f}% with streamed stores\n",
             st.wall_seconds, st.wall_seconds > 0 ? double(total) / st.wall_seconds : 0.0,
             sys->rebuilds(), 100.0 * double(sys->streamed_steps()) / run_steps);
  fmt::print("memory: {:.1f} MB for the state and its lists ({:.0f} bytes per grain)\n",
             double(sys->memory_bytes()) / 1e6,
             double(sys->memory_bytes()) / double(std::max<std::size_t>(1, sys->grains().size())));
  fmt::print("final state hash {}; wrote {} (granudrag analyze {} --json)\n", st.state_hash,
             o.output, o.output);
  return 0;
}

}  // namespace gd
