#include "io/run_file.hpp"

#include "io/h5.hpp"
#include "io/run_layout.hpp"

namespace gd {

using namespace run_layout;

namespace {

RunStatus read_status(hid_t f, const std::string& path) {
  if (!h5::exists(f, "run")) throw h5::IoError(path + ": not a granudrag run file (no /run group)");
  h5::Handle g = h5::open_group(f, "run");
  RunStatus s;
  s.phi = h5::attr_double(g, "phi");
  s.diameter = h5::attr_double(g, "D");
  s.force = h5::attr_double(g, "F_ex");
  s.n = long(h5::attr_int(g, "N"));
  s.steps_done = long(h5::attr_int(g, "steps_done"));
  s.steps_total = long(h5::attr_int(g, "steps_total"));
  s.complete = h5::attr_int(g, "complete") != 0;
  s.wall_seconds = h5::attr_double(g, "wall_seconds");
  s.state_hash = h5::attr_string(g, "state_hash");
  s.threads = long(h5::attr_int(g, "threads"));
  if (h5::has_attr(g, "initial_hash")) s.initial_hash = h5::attr_string(g, "initial_hash");
  if (h5::has_attr(g, "force_path")) s.force_path = h5::attr_string(g, "force_path");
  return s;
}

void check_frame(hid_t f, const std::string& path, long frame) {
  const long n = long(h5::rows(f, "particles/grains/position/step"));
  if (frame < 0 || frame >= n)
    throw h5::IoError(path + ": no snapshot " + std::to_string(frame) + " (the file holds " +
                      std::to_string(n) + ")");
}

}  // namespace

RunRecord read_run(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  RunRecord r;
  r.status = read_status(f, path);
  r.config_toml = h5::read_string(f, "parameters/config");
  r.provenance = read_provenance(f);
  const std::vector<std::int64_t> step = h5::read<std::int64_t>(f, "observables/intruder/position/step");
  r.step.assign(step.begin(), step.end());
  r.time = h5::read<double>(f, "observables/intruder/position/time");
  const std::vector<double> pos = h5::read<double>(f, "observables/intruder/position/value");
  const std::vector<double> vel = h5::read<double>(f, "observables/intruder/velocity/value");
  r.fc = h5::read<double>(f, "observables/intruder/contact_force/value");
  r.contacts = h5::read<std::int32_t>(f, "observables/intruder/contact_count/value");
  const std::size_t n = r.step.size();
  if (r.time.size() != n || pos.size() != 3 * n || vel.size() != 3 * n || r.fc.size() != n ||
      r.contacts.size() != n)
    throw h5::IoError(path + ": the intruder's series have different lengths");
  r.x.resize(n);
  r.vx.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.x[i] = pos[3 * i], r.vx[i] = vel[3 * i];
  if (h5::exists(f, "restart/intruder")) {
    const std::vector<double> in = h5::read<double>(f, "restart/intruder");
    if (in.size() != 14) throw h5::IoError(path + ": /restart/intruder has the wrong length");
    r.intruder_mass = in[10];
  }
  r.has_com = h5::exists(f, kCentreSeries[0]);
  if (r.has_com) {
    const std::vector<double> cp = h5::read<double>(f, std::string(kCentreSeries[0]) + "/value");
    const std::vector<double> cv = h5::read<double>(f, std::string(kCentreSeries[1]) + "/value");
    if (cp.size() != 3 * n || cv.size() != 3 * n)
      throw h5::IoError(path + ": the grains' centre of mass and the intruder's series have "
                               "different lengths");
    r.com_x.resize(n);
    r.com_vx.resize(n);
    for (std::size_t i = 0; i < n; ++i) r.com_x[i] = cp[3 * i], r.com_vx[i] = cv[3 * i];
  }
  if (h5::exists(f, "checkpoints")) {
    const auto at = h5::read<std::int64_t>(f, "checkpoints/step");
    const auto hash = h5::read<std::uint64_t>(f, "checkpoints/state_hash");
    const auto threads = h5::read<std::int32_t>(f, "checkpoints/threads");
    if (hash.size() != at.size() || threads.size() != at.size())
      throw h5::IoError(path + ": the /checkpoints columns have different lengths");
    for (std::size_t i = 0; i < at.size(); ++i) r.checkpoints.push_back({long(at[i]), hash[i], int(threads[i])});
  }
  return r;
}

RestartState read_restart(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  if (!h5::exists(f, "restart")) throw h5::IoError(path + ": no /restart state to resume from");
  h5::Handle grp = h5::open_group(f, "restart");
  RestartState r;
  auto load = [&](const char* name, Doubles& d) {
    const std::vector<double> v = h5::read<double>(grp, name);
    d.assign(v.begin(), v.end());
  };
  Grains& g = r.grains;
  load("x", g.x), load("y", g.y), load("z", g.z);
  load("vx", g.vx), load("vy", g.vy), load("vz", g.vz);
  load("fx", g.fx), load("fy", g.fy), load("fz", g.fz);
  load("ref_x", r.ref_x), load("ref_y", r.ref_y), load("ref_z", r.ref_z);
  const std::vector<std::int32_t> id = h5::read<std::int32_t>(grp, "id");
  g.id.assign(id.begin(), id.end());
  const std::size_t n = g.x.size();
  for (const Doubles* a : {&g.y, &g.z, &g.vx, &g.vy, &g.vz, &g.fx, &g.fy, &g.fz, &r.ref_x, &r.ref_y, &r.ref_z})
    if (a->size() != n) throw h5::IoError(path + ": /restart arrays have different lengths");
  if (g.id.size() != n) throw h5::IoError(path + ": /restart/id has the wrong length");
  const std::vector<double> in = h5::read<double>(grp, "intruder");
  const std::vector<std::int64_t> c = h5::read<std::int64_t>(grp, "counters");
  if (in.size() != 14 || c.size() != 3) throw h5::IoError(path + ": /restart is incomplete");
  Intruder& t = r.intruder;
  t.x = in[0], t.y = in[1], t.z = in[2], t.vx = in[3], t.vy = in[4], t.vz = in[5];
  t.fx = in[6], t.fy = in[7], t.fz = in[8], t.diameter = in[9], t.mass = in[10];
  r.ref_intruder = {in[11], in[12], in[13]};
  r.steps = long(c[0]), r.rebuilds = long(c[1]), t.image = c[2];
  if (h5::exists(grp, "grain_images")) {
    const std::vector<std::int64_t> w = h5::read<std::int64_t>(grp, "grain_images");
    if (w.size() != 1) throw h5::IoError(path + ": /restart/grain_images has the wrong length");
    r.grain_images = w[0];
  }
  if (h5::exists(grp, "wx")) {  // friction: spins and contact histories
    g.spin = true;  // (the arrays are sized by the loads)
    load("wx", g.wx), load("wy", g.wy), load("wz", g.wz);
    load("tx", g.tx), load("ty", g.ty), load("tz", g.tz);
    for (const Doubles* a : {&g.wx, &g.wy, &g.wz, &g.tx, &g.ty, &g.tz})
      if (a->size() != n) throw h5::IoError(path + ": /restart spin arrays have the wrong length");
    const std::vector<double> sp = h5::read<double>(grp, "intruder_spin");
    if (sp.size() != 6) throw h5::IoError(path + ": /restart/intruder_spin has the wrong length");
    t.wx = sp[0], t.wy = sp[1], t.wz = sp[2], t.tx = sp[3], t.ty = sp[4], t.tz = sp[5];
    r.history.grain = h5::read<std::int32_t>(grp, "history_grain");
    r.history.partner = h5::read<std::int32_t>(grp, "history_partner");
    r.history.xi = h5::read<double>(grp, "history_xi");
    if (r.history.partner.size() != r.history.grain.size() ||
        r.history.xi.size() != 3 * r.history.grain.size())
      throw h5::IoError(path + ": the /restart/history columns have different lengths");
  }
  return r;
}

long snapshot_count(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  if (!h5::exists(f, "particles/grains/position/step"))
    throw h5::IoError(path + ": not a granudrag run file (no /particles/grains/position)");
  return long(h5::rows(f, "particles/grains/position/step"));
}

Snapshot read_snapshot(const std::string& path, long frame) {
  h5::Handle f = h5::open_file(path);
  if (!h5::exists(f, "particles/grains/position/step"))
    throw h5::IoError(path + ": not a granudrag run file (no /particles/grains/position)");
  check_frame(f, path, frame);
  const hsize_t at = hsize_t(frame);
  Snapshot s;
  s.step = long(h5::read_rows<std::int64_t>(f, "particles/grains/position/step", at, 1)[0]);
  s.time = h5::read_rows<double>(f, "particles/grains/position/time", at, 1)[0];
  s.position = h5::read_rows<double>(f, "particles/grains/position/value", at, 1);
  s.velocity = h5::read_rows<double>(f, "particles/grains/velocity/value", at, 1);
  if (s.velocity.size() != s.position.size())
    throw h5::IoError(path + ": the snapshot's positions and velocities differ in size");
  const std::vector<double> ip = h5::read_rows<double>(f, "particles/intruder/position/value", at, 1);
  const std::vector<double> iv = h5::read_rows<double>(f, "particles/intruder/velocity/value", at, 1);
  if (ip.size() != 3 || iv.size() != 3) throw h5::IoError(path + ": the intruder's snapshot is not 3 numbers");
  for (int k = 0; k < 3; ++k) s.intruder_position[k] = ip[k], s.intruder_velocity[k] = iv[k];
  // Frame f's contacts are rows [sum(count[:f]), sum(count[:f + 1])) of /contacts.
  const std::vector<std::int64_t> count = h5::read<std::int64_t>(f, "contacts/count");
  if (count.size() <= at) throw h5::IoError(path + ": /contacts/count is shorter than the snapshots");
  std::int64_t first = 0;
  for (hsize_t k = 0; k < at; ++k) first += count[k];
  const hsize_t rows = hsize_t(count[at]);
  const std::vector<std::int32_t> pairs = h5::read_rows<std::int32_t>(f, "contacts/pairs", hsize_t(first), rows);
  const std::vector<double> force = h5::read_rows<double>(f, "contacts/normal_force", hsize_t(first), rows);
  s.contacts.resize(rows);
  for (hsize_t c = 0; c < rows; ++c) s.contacts[c] = {pairs[2 * c], pairs[2 * c + 1], force[c]};
  return s;
}

}  // namespace gd
