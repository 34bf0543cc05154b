#include "io/run_writer.hpp"

#include <filesystem>

#include "io/h5.hpp"
#include "io/run_layout.hpp"
#include "kernels/state_hash.hpp"

namespace gd {

namespace fs = std::filesystem;
using namespace run_layout;

namespace {

// step and time of an H5MD element, growing along with its value.
void create_element_clock(hid_t f, const std::string& group, hsize_t chunk) {
  h5::create_growing<std::int64_t>(f, group + "/step", {}, chunk);
  h5::create_growing<double>(f, group + "/time", {}, chunk);
}

void create_layout(hid_t f, long n) {
  h5::Handle h5md = h5::create_group(f, "h5md");
  h5::set_attr(h5md, "version", std::string("1.1"));
  const hsize_t sc = 4096, fc = 1, N = hsize_t(n);
  for (const char* g : kSeries) create_element_clock(f, g, sc);
  h5::create_growing<double>(f, "observables/intruder/position/value", {3}, sc);
  h5::create_growing<double>(f, "observables/intruder/velocity/value", {3}, sc);
  h5::create_growing<double>(f, "observables/intruder/contact_force/value", {}, sc);
  h5::create_growing<std::int32_t>(f, "observables/intruder/contact_count/value", {}, sc);
  for (const char* g : kCentreSeries) {
    create_element_clock(f, g, sc);
    h5::create_growing<double>(f, std::string(g) + "/value", {3}, sc);
  }
  h5::Handle com = h5::open_group(f, "observables/grains/center_of_mass");
  h5::set_attr(com, "description", std::string("mean position (x unwrapped) and mean velocity of "
                                               "the grains, the intruder excluded"));
  for (const char* g : kFrames) create_element_clock(f, g, fc);
  // A chunk per frame of N grains: a frame is read without decompressing the others.
  h5::create_growing<double>(f, "particles/grains/position/value", {N, 3}, fc);
  h5::create_growing<double>(f, "particles/grains/velocity/value", {N, 3}, fc);
  h5::create_growing<double>(f, "particles/intruder/position/value", {3}, 64);
  h5::create_growing<double>(f, "particles/intruder/velocity/value", {3}, 64);
  h5::create_growing<std::int64_t>(f, "contacts/count", {}, 64);
  h5::create_growing<std::int32_t>(f, "contacts/pairs", {2}, 16384);
  h5::create_growing<double>(f, "contacts/normal_force", {}, 16384);
  h5::Handle grains = h5::open_group(f, "particles/grains");
  h5::set_attr(grains, "order", std::string("id (row r is grain r + 1)"));
}

void append_clock(hid_t f, const std::string& g, const std::vector<std::int64_t>& step,
                  const std::vector<double>& time) {
  h5::append(f, g + "/step", step.data(), step.size());
  h5::append(f, g + "/time", time.data(), time.size());
}

void append_samples(hid_t f, const std::vector<Sample>& s, bool com) {
  if (s.empty()) return;
  const std::size_t n = s.size();
  std::vector<std::int64_t> step(n);
  std::vector<double> time(n), pos(3 * n), vel(3 * n), fc(n), cpos(3 * n), cvel(3 * n);
  std::vector<std::int32_t> cc(n);
  for (std::size_t i = 0; i < n; ++i) {
    step[i] = s[i].step, time[i] = s[i].time, fc[i] = s[i].fc, cc[i] = s[i].contacts;
    for (int k = 0; k < 3; ++k) {
      pos[3 * i + k] = s[i].pos[k], vel[3 * i + k] = s[i].vel[k];
      cpos[3 * i + k] = s[i].com_pos[k], cvel[3 * i + k] = s[i].com_vel[k];
    }
  }
  if (com) {
    for (const char* g : kCentreSeries) append_clock(f, g, step, time);
    h5::append(f, std::string(kCentreSeries[0]) + "/value", cpos.data(), n);
    h5::append(f, std::string(kCentreSeries[1]) + "/value", cvel.data(), n);
  }
  for (const char* g : kSeries) append_clock(f, g, step, time);
  h5::append(f, "observables/intruder/position/value", pos.data(), n);
  h5::append(f, "observables/intruder/velocity/value", vel.data(), n);
  h5::append(f, "observables/intruder/contact_force/value", fc.data(), n);
  h5::append(f, "observables/intruder/contact_count/value", cc.data(), n);
}

void append_snapshots(hid_t f, const std::vector<Snapshot>& frames) {
  for (const Snapshot& s : frames) {
    const std::vector<std::int64_t> step{s.step};
    const std::vector<double> time{s.time};
    for (const char* g : kFrames) append_clock(f, g, step, time);
    h5::append(f, "particles/grains/position/value", s.position.data(), 1);
    h5::append(f, "particles/grains/velocity/value", s.velocity.data(), 1);
    h5::append(f, "particles/intruder/position/value", s.intruder_position, 1);
    h5::append(f, "particles/intruder/velocity/value", s.intruder_velocity, 1);
    const std::int64_t count = std::int64_t(s.contacts.size());
    h5::append(f, "contacts/count", &count, 1);
    std::vector<std::int32_t> pairs(2 * s.contacts.size());
    std::vector<double> force(s.contacts.size());
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      pairs[2 * c] = s.contacts[c].i, pairs[2 * c + 1] = s.contacts[c].j;
      force[c] = s.contacts[c].force;
    }
    h5::append(f, "contacts/pairs", pairs.data(), s.contacts.size());
    h5::append(f, "contacts/normal_force", force.data(), s.contacts.size());
  }
}

namespace {
// The contacts' histories (friction): as many rows as contacts, so rewritten whole.
void write_history(hid_t grp, const HistoryRecords& h) {
  for (const char* name : {"history_grain", "history_partner", "history_xi"}) h5::truncate(grp, name, 0);
  h5::append(grp, "history_grain", h.grain.data(), h.size());
  h5::append(grp, "history_partner", h.partner.data(), h.size());
  h5::append(grp, "history_xi", h.xi.data(), h.size());
}
}  // namespace

// /restart: arrays in memory order, written whole each time (N is fixed). With friction
// also the spins (wx .. tz, intruder_spin = wx wy wz tx ty tz) and the contacts' histories
// (history_grain, history_partner: ids, 0 the intruder, -(w + 1) wall grain w; history_xi).
void write_restart(hid_t f, const RestartState& r, bool fresh, bool com) {
  const Grains& g = r.grains;
  const std::pair<const char*, const Doubles*> spin_arrays[] = {
      {"wx", &g.wx}, {"wy", &g.wy}, {"wz", &g.wz}, {"tx", &g.tx}, {"ty", &g.ty}, {"tz", &g.tz}};
  const double intruder_spin[] = {r.intruder.wx, r.intruder.wy, r.intruder.wz,
                                  r.intruder.tx, r.intruder.ty, r.intruder.tz};
  const std::pair<const char*, const Doubles*> arrays[] = {
      {"x", &g.x},         {"y", &g.y},         {"z", &g.z},         {"vx", &g.vx},
      {"vy", &g.vy},       {"vz", &g.vz},       {"fx", &g.fx},       {"fy", &g.fy},
      {"fz", &g.fz},       {"ref_x", &r.ref_x}, {"ref_y", &r.ref_y}, {"ref_z", &r.ref_z}};
  const Intruder& in = r.intruder;
  const double intruder[] = {in.x,  in.y,  in.z,  in.vx, in.vy, in.vz, in.fx, in.fy,
                             in.fz, in.diameter, in.mass, r.ref_intruder[0], r.ref_intruder[1],
                             r.ref_intruder[2]};
  const std::int64_t counters[] = {r.steps, r.rebuilds, in.image};
  const std::vector<std::int32_t> id(g.id.begin(), g.id.end());
  if (fresh) {
    h5::Handle grp = h5::create_group(f, "restart");
    h5::set_attr(grp, "layout", std::string("grain arrays in memory order; intruder = x y z vx vy vz "
                                            "fx fy fz diameter mass ref_x ref_y ref_z; counters = "
                                            "steps rebuilds image"));
    for (auto [name, a] : arrays) h5::write(grp, name, a->data(), {hsize_t(a->size())}, false);
    h5::write(grp, "id", id.data(), {hsize_t(id.size())}, false);
    h5::write(grp, "intruder", intruder, {14}, false);
    h5::write(grp, "counters", counters, {3}, false);
    h5::write(grp, "grain_images", &r.grain_images, {1}, false);
    if (g.spin) {
      for (auto [name, a] : spin_arrays) h5::write(grp, name, a->data(), {hsize_t(a->size())}, false);
      h5::write(grp, "intruder_spin", intruder_spin, {6}, false);
      h5::create_growing<std::int32_t>(grp, "history_grain", {}, 4096);
      h5::create_growing<std::int32_t>(grp, "history_partner", {}, 4096);
      h5::create_growing<double>(grp, "history_xi", {3}, 4096);
      write_history(grp, r.history);
    }
    return;
  }
  h5::Handle grp = h5::open_group(f, "restart");
  for (auto [name, a] : arrays) h5::overwrite(grp, name, a->data());
  h5::overwrite(grp, "id", id.data());
  h5::overwrite(grp, "intruder", intruder);
  h5::overwrite(grp, "counters", counters);
  if (com) h5::overwrite(grp, "grain_images", &r.grain_images);
  if (g.spin) {
    for (auto [name, a] : spin_arrays) h5::overwrite(grp, name, a->data());
    h5::overwrite(grp, "intruder_spin", intruder_spin);
    write_history(grp, r.history);
  }
}

void write_status(hid_t f, const RunStatus& s) {
  h5::Handle g = h5::create_group(f, "run");
  h5::set_attr(g, "phi", s.phi);
  h5::set_attr(g, "D", s.diameter);
  h5::set_attr(g, "F_ex", s.force);
  h5::set_attr(g, "N", std::int64_t(s.n));
  h5::set_attr(g, "steps_done", std::int64_t(s.steps_done));
  h5::set_attr(g, "steps_total", std::int64_t(s.steps_total));
  h5::set_attr(g, "complete", std::int64_t(s.complete));
  h5::set_attr(g, "wall_seconds", s.wall_seconds);
  h5::set_attr(g, "steps_per_second", s.wall_seconds > 0 ? double(s.steps_done) / s.wall_seconds : 0.0);
  h5::set_attr(g, "state_hash", s.state_hash);
  h5::set_attr(g, "threads", std::int64_t(s.threads));
  if (!s.initial_hash.empty()) h5::set_attr(g, "initial_hash", s.initial_hash);
  if (!s.force_path.empty()) h5::set_attr(g, "force_path", s.force_path);
}

// One row of /checkpoints for the state being committed. A file from before the table
// gets it at its first checkpoint after a resume (its earlier checkpoints go unrecorded).
void append_checkpoint(hid_t f, const RunStatus& s) {
  if (!h5::exists(f, "checkpoints")) {
    h5::create_growing<std::int64_t>(f, "checkpoints/step", {}, 256);
    h5::create_growing<std::uint64_t>(f, "checkpoints/state_hash", {}, 256);
    h5::create_growing<std::int32_t>(f, "checkpoints/threads", {}, 256);
    h5::Handle g = h5::open_group(f, "checkpoints");
    h5::set_attr(g, "description", std::string("one row per checkpoint: the step, the state hash there "
                                               "(granudrag verify recomputes it) and the thread count"));
  }
  const std::int64_t step = s.steps_done;
  const std::uint64_t hash = parse_hash_hex(s.state_hash);
  const std::int32_t threads = std::int32_t(s.threads);
  h5::append(f, "checkpoints/step", &step, 1);
  h5::append(f, "checkpoints/state_hash", &hash, 1);
  h5::append(f, "checkpoints/threads", &threads, 1);
}

}  // namespace

RunWriter::RunWriter(std::string path, Overwrite policy, bool resume)
    : path_(std::move(path)), policy_(policy), exists_(resume) {
  if (resume) {
    if (!fs::exists(path_)) throw h5::IoError(path_ + ": no run file to resume");
    policy_ = Overwrite::Allow;
    h5::Handle f = h5::open_file(path_);
    com_ = h5::exists(f, kCentreSeries[0]);
  } else {
    AtomicFile probe(path_, policy_);  // refuse now, not after an hour of running
  }
}

void RunWriter::commit(const RunStatus& status, const RestartState& state,
                       const std::string& config_toml, const Provenance& prov) {
  AtomicFile out(path_, policy_);
  {
    h5::Handle f;
    if (exists_) {
      fs::copy_file(path_, out.temp_path(), fs::copy_options::overwrite_existing);
      f = h5::open_file(out.temp_path(), true);
    } else {
      f = h5::create_file(out.temp_path());
      create_layout(f, long(state.grains.size()));
      h5::write_string(f, "parameters/config", config_toml);
    }
    {
      h5::Handle h5md = h5::open_group(f, "h5md");
      h5::set_attr(h5md, "creator", std::string("granudrag ") + prov.version);
    }
    append_samples(f, samples_, com_);
    append_snapshots(f, snapshots_);
    write_restart(f, state, !exists_, com_);
    write_status(f, status);
    if (!status.state_hash.empty()) append_checkpoint(f, status);
    write_provenance(f, prov);
    h5::flush(f);
    h5::close_file(f, out.temp_path());
  }
  out.commit();
  exists_ = true;
  policy_ = Overwrite::Allow;
  samples_.clear();
  snapshots_.clear();
}

}  // namespace gd
