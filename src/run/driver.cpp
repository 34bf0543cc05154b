#include "run/driver.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "sim/health.hpp"
#include "sim/observables.hpp"
#include "io/pack_file.hpp"
#include "kernels/state_hash.hpp"

namespace gd {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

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

RunDriver::RunDriver(System& system, RunWriter& writer, RunStatus status, std::string config_toml,
                     Provenance prov, bool resumed, const DriverSchedule& schedule)
    : sys_(system),
      writer_(writer),
      st_(std::move(status)),
      config_toml_(std::move(config_toml)),
      prov_(std::move(prov)),
      sch_(schedule),
      have_checkpoint_(resumed),
      prev_checkpoint_step_(system.steps()) {
  if (sch_.sample_every <= 0 || sch_.progress_every <= 0 || sch_.energy_every <= 0)
    throw std::invalid_argument("RunDriver: sample_every, progress_every and energy_every must be positive");
  st_.steps_total = sch_.total_steps;
  if (!resumed) {
    writer_.add(sample_of(sys_));
    if (sch_.snapshot_every > 0) writer_.add(snapshot_of(sys_));
  }
}

void RunDriver::checkpoint(bool complete) {
  st_.steps_done = sys_.steps();
  st_.complete = complete;
  st_.wall_seconds = wall_before_ + (now_seconds() - loop_start_);
  st_.state_hash = hash_hex(sys_.hash());
  try {
    writer_.commit(st_, sys_.restart_state(), config_toml_, prov_);
  } catch (const std::exception& e) {  // a full disk, say: the old file is untouched
    throw std::runtime_error(fmt::format(
        "cannot write the checkpoint at step {} ({}); {}", sys_.steps(), e.what(),
        have_checkpoint_ ? fmt::format("{} still holds the one of step {}: free space and --resume",
                                       writer_.path(), prev_checkpoint_step_)
                         : std::string("no checkpoint had been written")));
  }
  prev_checkpoint_step_ = sys_.steps();
  last_checkpoint_ = now_seconds();
  have_checkpoint_ = true;
}

DriverResult RunDriver::run(const DriverHooks& hooks) {
  DriverResult result;
  result.first_step = sys_.steps();
  loop_start_ = now_seconds();
  last_checkpoint_ = loop_start_;
  wall_before_ = st_.wall_seconds;
  const long total = sch_.total_steps, every = sch_.sample_every, snap = sch_.snapshot_every,
             ck = sch_.checkpoint_every, progress_every = sch_.progress_every;
  const EnergyBalance balance(sys_);
  // The system advances from one step where it is read (a sample, snapshot, checkpoint or
  // progress call) to the next: System::advance() is faster over longer stretches. The
  // progress interval bounds a stretch, so stop requests and timed checkpoints are seen
  // within progress_every steps (a fraction of a second).
  auto next_multiple = [](long s, long k) { return (s / k + 1) * k; };
  auto next_event = [&](long s) {
    long e = std::min(total, next_multiple(s, progress_every));
    for (long k : {every, snap, ck})
      if (k > 0) e = std::min(e, next_multiple(s, k));
    return e;
  };
  while (sys_.steps() < total) {
    sys_.advance(next_event(sys_.steps()) - sys_.steps());
    const long s = sys_.steps();
    const bool due = ck > 0 ? s % ck == 0 : now_seconds() - last_checkpoint_ > sch_.checkpoint_seconds;
    if (s % every == 0 || due) {
      // Faults never reach a checkpoint: the file keeps the last good state. The energy
      // balance costs a pass over the pairs: every energy_every samples and before each
      // checkpoint (a dt too large grows the energy exponentially, so it is caught within
      // a few of its checks).
      std::string fault = health_fault(sys_, sch_.max_overlap);
      if (fault.empty() && (due || s % (sch_.energy_every * every) == 0)) fault = balance.check(sys_);
      if (!fault.empty()) {
        result.end = DriverResult::End::Fault;
        result.step = s;
        result.fault = have_checkpoint_ ? fmt::format("{}; {} keeps the last good checkpoint (step {})", fault,
                                                      writer_.path(), st_.steps_done)
                                        : fmt::format("{}; no checkpoint had been written", fault);
        result.status = st_;
        return result;
      }
      if (s % every == 0) writer_.add(sample_of(sys_));
    }
    if (snap > 0 && s % snap == 0) writer_.add(snapshot_of(sys_));
    if (const int stop = hooks.stop_requested ? hooks.stop_requested() : 0) {
      checkpoint(false);
      result.end = DriverResult::End::Stopped;
      result.step = s;
      result.stop = stop;
      result.status = st_;
      return result;
    }
    if (due && s < total) checkpoint(false);
    if ((s % progress_every == 0 || s == total) && hooks.progress) hooks.progress(sys_);
  }
  checkpoint(true);
  result.end = DriverResult::End::Complete;
  result.step = sys_.steps();
  result.status = st_;
  return result;
}

}  // namespace gd
