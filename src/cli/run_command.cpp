#include "run_command.hpp"

#include <algorithm>
#include <fmt/core.h>

#include <chrono>
#include <csignal>
#include <optional>

#include "common.hpp"
#include "h5.hpp"
#include "health.hpp"
#include "observables.hpp"
#include "pack_file.hpp"
#include "progress.hpp"
#include "run_file.hpp"
#include "run_writer.hpp"
#include "state_hash.hpp"
#include "xdmf.hpp"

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

Sample sample_of(const System& s) {
  const Intruder& in = s.intruder();
  const IntruderContacts ic = intruder_contacts(s);
  Sample m;
  m.step = s.steps();
  m.time = s.time();
  m.pos[0] = s.intruder_unwrapped_x(), m.pos[1] = in.y, m.pos[2] = in.z;
  m.vel[0] = in.vx, m.vel[1] = in.vy, m.vel[2] = in.vz;
  m.fc = ic.fc;
  m.contacts = ic.count;
  const CentreOfMass com = grains_centre_of_mass(s);
  std::copy(com.position.begin(), com.position.end(), m.com_pos);
  std::copy(com.velocity.begin(), com.velocity.end(), m.com_vel);
  return m;
}

Snapshot snapshot_of(const System& s) {
  const Grains g = in_id_order(s.grains());
  const Intruder& in = s.intruder();
  Snapshot f;
  f.step = s.steps();
  f.time = s.time();
  f.position = interleave(g.x, g.y, g.z);
  f.velocity = interleave(g.vx, g.vy, g.vz);
  const double ip[3] = {s.intruder_unwrapped_x(), in.y, in.z}, iv[3] = {in.vx, in.vy, in.vz};
  std::copy(ip, ip + 3, f.intruder_position);
  std::copy(iv, iv + 3, f.intruder_velocity);
  for (const NormalForce& c : contact_network(s)) f.contacts.push_back({c.i, c.j, c.force});
  return f;
}

// A resumed run must be the same run: only its length, thread count and checkpoint
// interval may change (and where its packing came from, which no longer matters).
void check_same_run(const Config& stored, const Config& c, const std::string& path) {
  for (const std::string& key : differing_keys(stored, c)) {
    if (key == "run.steps" || key == "run.duration" || key == "run.threads" ||
        key == "output.checkpoint_every" || key.rfind("packing.", 0) == 0)
      continue;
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
    const Config stored = parse_config(prev.config_toml, o.output + ":/parameters/config");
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
    st.force_path = c.engine.strategy;
    writer.add(sample_of(*sys));
    if (c.output.snapshot_every > 0) writer.add(snapshot_of(*sys));
  }
  st.threads = threads;
  st.steps_total = total;

  Progress bar("run", total);
  bar.update(sys->steps());  // the origin of the rate and ETA
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto last_checkpoint = t0;
  const double wall_before = st.wall_seconds;
  double x_prev = sys->intruder_unwrapped_x(), t_prev = sys->time(), v_recent = 0;
  bool have_checkpoint = o.resume;
  long prev_checkpoint_step = sys->steps();
  auto checkpoint = [&](bool complete) {
    st.steps_done = sys->steps();
    st.complete = complete;
    st.wall_seconds = wall_before + std::chrono::duration<double>(Clock::now() - t0).count();
    st.state_hash = hash_hex(sys->hash());
    try {
      writer.commit(st, sys->restart_state(), config_toml, prov);
    } catch (const std::exception& e) {  // a full disk, say: the old file is untouched
      bar.finish();
      throw std::runtime_error(fmt::format(
          "cannot write the checkpoint at step {} ({}); {}", sys->steps(), e.what(),
          have_checkpoint ? fmt::format("{} still holds the one of step {}: free space and --resume",
                                        o.output, prev_checkpoint_step)
                          : std::string("no checkpoint had been written")));
    }
    prev_checkpoint_step = sys->steps();
    last_checkpoint = Clock::now();
    have_checkpoint = true;
  };

  const long every = c.output.sample_every, snap = c.output.snapshot_every, ck = c.output.checkpoint_every;
  const EnergyBalance balance(*sys);
  // The system advances from one step where it is read (a sample, snapshot, checkpoint or
  // progress line) to the next: System::advance() is faster over longer stretches. The
  // progress interval bounds a stretch, so signals and timed checkpoints are seen within
  // kProgressEvery steps (a fraction of a second).
  auto next_multiple = [](long s, long k) { return (s / k + 1) * k; };
  auto next_event = [&](long s) {
    long e = std::min(total, next_multiple(s, kProgressEvery));
    for (long k : {every, snap, ck})
      if (k > 0) e = std::min(e, next_multiple(s, k));
    return e;
  };
  const long first_step = sys->steps();
  while (sys->steps() < total) {
    sys->advance(next_event(sys->steps()) - sys->steps());
    const long s = sys->steps();
    const bool due = ck > 0 ? s % ck == 0
                            : std::chrono::duration<double>(Clock::now() - last_checkpoint).count() > kCheckpointSeconds;
    if (s % every == 0 || due) {
      // Faults never reach a checkpoint: the file keeps the last good state. The energy
      // balance costs a pass over the pairs: every kEnergySamples samples and before
      // each checkpoint (a dt too large grows the energy exponentially, so it is caught
      // within a few of its checks).
      std::string fault = health_fault(*sys, c.engine.max_overlap);
      if (fault.empty() && (due || s % (kEnergySamples * every) == 0)) fault = balance.check(*sys);
      if (!fault.empty()) {
        bar.finish();
        throw NumericalFault(
            have_checkpoint ? fmt::format("{}; {} keeps the last good checkpoint (step {})", fault,
                                          o.output, st.steps_done)
                            : fmt::format("{}; no checkpoint had been written", fault));
      }
      if (s % every == 0) writer.add(sample_of(*sys));
    }
    if (snap > 0 && s % snap == 0) writer.add(snapshot_of(*sys));
    if (g_stop_signal) {
      checkpoint(false);
      bar.finish();
      const int sig = g_stop_signal;
      fmt::print(stderr, "granudrag: stopped by {} at step {}; checkpoint written to {}; continue with "
                         "--resume\n", sig == SIGINT ? "SIGINT" : "SIGTERM", s, o.output);
      return 128 + sig;
    }
    if (due && s < total) checkpoint(false);
    if (s % kProgressEvery == 0 || s == total) {
      const double t = sys->time(), x = sys->intruder_unwrapped_x();
      if (t > t_prev) v_recent = (x - x_prev) / (t - t_prev);
      if (s % 5000 == 0) x_prev = x, t_prev = t;
      bar.update(s, fmt::format("V {:+.4f}", v_recent));
    }
  }
  checkpoint(true);
  bar.finish();
  // The snapshots for ParaView / VisIt: RUN.xdmf points into the run file.
  if (c.output.snapshot_every > 0) write_xdmf(o.output, Overwrite::Allow);
  const double run_steps = double(std::max(1L, total - first_step));
  fmt::print("time loop: {:.2f} s, {:.0f} steps/s, {} list rebuilds, {:.0f}% of the steps two per "
             "sweep, {:.0f}% with streamed stores\n",
             st.wall_seconds, st.wall_seconds > 0 ? double(total) / st.wall_seconds : 0.0,
             sys->rebuilds(), 100.0 * double(sys->paired_steps()) / run_steps,
             100.0 * double(sys->streamed_steps()) / run_steps);
  fmt::print("memory: {:.1f} MB for the state and its lists ({:.0f} bytes per grain)\n",
             double(sys->memory_bytes()) / 1e6,
             double(sys->memory_bytes()) / double(std::max<std::size_t>(1, sys->grains().size())));
  fmt::print("final state hash {}; wrote {} (granudrag analyze {} --json)\n", st.state_hash,
             o.output, o.output);
  return 0;
}

}  // namespace gd
