// The run file: records written over several checkpoints read back whole, in the
// H5MD-style layout of src/io/run_file.hpp, and the restart state round-trips exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/h5.hpp"
#include "sim/observables.hpp"
#include "io/pack_file.hpp"
#include "io/run_file.hpp"
#include "io/run_writer.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

EngineParams params() {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.5, 10};
  p.external_force = 0.2;
  return p;
}

Sample sample_at(const System& s) {
  Sample m;
  m.step = s.steps();
  m.time = s.time();
  m.pos[0] = s.intruder_unwrapped_x();
  m.vel[0] = s.intruder().vx;
  m.fc = intruder_contacts(s).fc;
  m.contacts = intruder_contacts(s).count;
  const CentreOfMass c = grains_centre_of_mass(s);
  m.com_pos[0] = c.position[0] + 100.0 * double(m.step);  // distinct per sample
  m.com_vel[0] = c.velocity[0];
  return m;
}

TEST(RunFile, RecordsOfSeveralCheckpointsReadBackInTheLayout) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  System s = test::relaxed_system(params(), 0.6, 1.5, 0.0, 4);
  const long n = long(s.grains().size());
  RunWriter w(path, Overwrite::Refuse, false);
  RunStatus st;
  st.n = n;
  st.phi = 0.6;
  std::vector<Sample> written;
  for (int c = 0; c < 3; ++c) {  // three checkpoints
    for (int k = 0; k < 4; ++k) {
      written.push_back(sample_at(s));
      w.add(written.back());
      s.advance(10);
    }
    Snapshot f;
    f.step = s.steps();
    f.position.assign(3 * std::size_t(n), double(c));
    f.velocity.assign(3 * std::size_t(n), -double(c));
    for (const NormalForce& nf : contact_network(s)) f.contacts.push_back({nf.i, nf.j, nf.force});
    w.add(f);
    st.steps_done = s.steps();
    w.commit(st, s.restart_state(), "[system]\nphi = 0.6\n", current_provenance(1));
  }
  const RunRecord r = read_run(path);
  ASSERT_EQ(r.step.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(r.step[i], written[i].step);
    EXPECT_EQ(r.x[i], written[i].pos[0]);
    EXPECT_EQ(r.vx[i], written[i].vel[0]);
    EXPECT_EQ(r.fc[i], written[i].fc);
    EXPECT_EQ(r.contacts[i], written[i].contacts);
    EXPECT_EQ(r.com_x[i], written[i].com_pos[0]);
    EXPECT_EQ(r.com_vx[i], written[i].com_vel[0]);
  }
  EXPECT_TRUE(r.has_com);
  EXPECT_EQ(r.intruder_mass, s.intruder().mass);
  EXPECT_EQ(r.status.steps_done, s.steps());
  EXPECT_EQ(r.config_toml, "[system]\nphi = 0.6\n");

  h5::Handle f = h5::open_file(path);
  std::vector<hsize_t> dims;
  const auto pos = h5::read<double>(f, "particles/grains/position/value", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{3, hsize_t(n), 3}));
  EXPECT_EQ(pos[3 * std::size_t(n)], 1.0);  // frame 1 holds the value written second
  const auto count = h5::read<std::int64_t>(f, "contacts/count");
  const auto pairs = h5::read<std::int32_t>(f, "contacts/pairs", &dims);
  ASSERT_EQ(count.size(), 3u);
  EXPECT_EQ(std::int64_t(dims[0]), count[0] + count[1] + count[2]);
  EXPECT_GT(count[0], 0);
  for (const char* name : {"observables/intruder/velocity/value", "observables/intruder/contact_count/step",
                           "observables/intruder/contact_force/time", "h5md", "provenance", "run"})
    EXPECT_TRUE(h5::exists(f, name)) << name;

  // The restart state is the System's, bit for bit.
  const RestartState a = s.restart_state(), b = read_restart(path);
  EXPECT_EQ(a.grains.x, b.grains.x);
  EXPECT_EQ(a.grains.vz, b.grains.vz);
  EXPECT_EQ(a.grains.fy, b.grains.fy);
  EXPECT_EQ(a.grains.id, b.grains.id);
  EXPECT_EQ(a.ref_z, b.ref_z);
  EXPECT_EQ(a.intruder.x, b.intruder.x);
  EXPECT_EQ(a.intruder.image, b.intruder.image);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.grain_images, b.grain_images);
  EXPECT_EQ(System(params(), b).hash(), s.hash());
}

TEST(RunFile, RefusesToReplaceAnExistingFile) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  { std::ofstream(path) << "precious"; }
  EXPECT_THROW(RunWriter(path, Overwrite::Refuse, false), h5::IoError);
  EXPECT_NO_THROW(RunWriter(path, Overwrite::Allow, false));
  EXPECT_EQ(fs::file_size(path), 8u);  // nothing written until a commit
}

TEST(RunFile, ACorruptFileIsAnIoErrorNamingIt) {
  TempDir tmp;
  const std::string path = tmp.file("bad.h5");
  { std::ofstream(path) << "not hdf5 at all"; }
  try {
    read_run(path);
    FAIL();
  } catch (const h5::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(PackFile, RoundTripInIdOrder) {
  TempDir tmp;
  System s = test::relaxed_system(params(), 0.6, 1.5, 0.0, 8);
  ASSERT_FALSE(std::is_sorted(s.grains().id.begin(), s.grains().id.end()))
      << "memory order is id order: the round trip would not test the reordering";
  Packing p;
  p.cylinder = params().cylinder;
  p.grains = s.grains();
  p.intruder = s.intruder();
  p.phi = 0.6;
  p.seed = 8;
  p.report.max_overlap = 1e-3;
  write_packing(tmp.file("p.h5"), p, current_provenance(1), Overwrite::Refuse);
  const Packing q = read_packing(tmp.file("p.h5"));
  const Grains a = in_id_order(p.grains);
  EXPECT_EQ(q.grains.x, a.x);
  EXPECT_EQ(q.grains.z, a.z);
  EXPECT_EQ(q.grains.id, a.id);
  EXPECT_EQ(q.intruder.diameter, 1.5);
  EXPECT_EQ(q.report.max_overlap, 1e-3);
  EXPECT_THROW(write_packing(tmp.file("p.h5"), p, current_provenance(1), Overwrite::Refuse), h5::IoError);
}

}  // namespace
}  // namespace gd
