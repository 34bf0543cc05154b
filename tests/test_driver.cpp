// The run driver (src/run/driver.hpp): a run cut in two by a checkpoint ends in the state of
// one uninterrupted run with the same records; a stop request ends at a checkpoint that a
// resume continues from; a health fault stops the run with its reason and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "run/driver.hpp"
#include "sim/observables.hpp"
#include "setup/packing.hpp"
#include "io/run_file.hpp"
#include "io/run_writer.hpp"
#include "kernels/state_hash.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

using test::TempDir;

const char* const kConfig = "[system]\nphi = 0.6\n";

EngineParams params() {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.5, 10};
  p.external_force = 0.2;
  return p;
}

System fresh() { return test::relaxed_system(params(), 0.6, 1.5, 0.02, 4); }

RunStatus new_status(const System& s) {
  RunStatus st;
  st.phi = 0.6, st.diameter = 1.5, st.force = 0.2;
  st.n = long(s.grains().size());
  st.threads = 1;
  st.initial_hash = hash_hex(s.hash());
  return st;
}

DriverSchedule schedule(long total) {
  DriverSchedule d;
  d.total_steps = total;
  d.sample_every = 10;
  d.snapshot_every = 200;
  d.checkpoint_every = 100;
  d.progress_every = 50;
  return d;
}

// A new run of `total` steps into `path`.
DriverResult run_new(System& s, const std::string& path, const DriverSchedule& d, const DriverHooks& hooks = {}) {
  RunWriter w(path, Overwrite::Refuse, false);
  RunDriver driver(s, w, new_status(s), kConfig, current_provenance(1), false, d);
  return driver.run(hooks);
}

// Resumes `path` (as `granudrag run --resume`) up to d.total_steps; the state ends in `out`.
DriverResult resume(const std::string& path, const DriverSchedule& d, std::optional<System>& out) {
  const RunRecord prev = read_run(path);
  out.emplace(params(), read_restart(path));
  RunWriter w(path, Overwrite::Refuse, true);
  RunDriver driver(*out, w, prev.status, kConfig, current_provenance(1), true, d);
  return driver.run();
}

TEST(RunDriver, TwoPartsWithACheckpointBetweenGiveTheStateAndRecordsOfOneRun) {
  TempDir tmp;
  const std::string one = tmp.file("one.h5"), two = tmp.file("two.h5");
  System a = fresh();
  long progress_calls = 0;
  DriverHooks hooks;
  hooks.progress = [&](const System& s) {
    ++progress_calls;
    EXPECT_EQ(s.steps() % 50, 0);
  };
  const DriverResult ra = run_new(a, one, schedule(600), hooks);
  EXPECT_EQ(ra.end, DriverResult::End::Complete);
  EXPECT_EQ(ra.step, 600);
  EXPECT_EQ(progress_calls, 12);
  EXPECT_TRUE(ra.status.complete);
  EXPECT_EQ(ra.status.state_hash, hash_hex(a.hash()));

  System b = fresh();
  const DriverResult rb = run_new(b, two, schedule(300));
  EXPECT_EQ(rb.end, DriverResult::End::Complete);
  EXPECT_TRUE(read_run(two).status.complete);
  std::optional<System> c;
  const DriverResult rc = resume(two, schedule(600), c);
  EXPECT_EQ(rc.end, DriverResult::End::Complete);
  EXPECT_EQ(rc.first_step, 300);
  EXPECT_EQ(c->hash(), a.hash());

  const RunRecord r1 = read_run(one), r2 = read_run(two);
  EXPECT_EQ(r2.status.state_hash, r1.status.state_hash);
  EXPECT_EQ(r2.status.steps_done, 600);
  EXPECT_TRUE(r2.status.complete);
  EXPECT_EQ(r2.status.initial_hash, r1.status.initial_hash);
  ASSERT_EQ(r1.step.size(), 61u);  // steps 0, 10, ..., 600, each once
  for (std::size_t i = 0; i < r1.step.size(); ++i) EXPECT_EQ(r1.step[i], long(10 * i));
  EXPECT_EQ(r2.step, r1.step);
  EXPECT_EQ(r2.x, r1.x);
  EXPECT_EQ(r2.vx, r1.vx);
  EXPECT_EQ(r2.fc, r1.fc);
  EXPECT_EQ(r2.com_x, r1.com_x);
  // Checkpoints at 100, ..., 500 and the end (the first part's end at 300 among them).
  ASSERT_EQ(r1.checkpoints.size(), 6u);
  ASSERT_EQ(r2.checkpoints.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(r1.checkpoints[k].step, long(100 * (k + 1)));
    EXPECT_EQ(r2.checkpoints[k].step, r1.checkpoints[k].step);
    EXPECT_EQ(r2.checkpoints[k].state_hash, r1.checkpoints[k].state_hash);
  }
  // Snapshots at 0, 200, 400, 600, read back one at a time.
  ASSERT_EQ(snapshot_count(one), 4);
  ASSERT_EQ(snapshot_count(two), 4);
  for (long f = 0; f < 4; ++f) {
    const Snapshot s1 = read_snapshot(one, f), s2 = read_snapshot(two, f);
    EXPECT_EQ(s1.step, 200 * f);
    EXPECT_EQ(s2.step, s1.step);
    EXPECT_EQ(s2.position, s1.position);
    EXPECT_EQ(s2.velocity, s1.velocity);
    ASSERT_EQ(s2.contacts.size(), s1.contacts.size());
    for (std::size_t k = 0; k < s1.contacts.size(); ++k) {
      EXPECT_EQ(s2.contacts[k].i, s1.contacts[k].i);
      EXPECT_EQ(s2.contacts[k].j, s1.contacts[k].j);
      EXPECT_EQ(s2.contacts[k].force, s1.contacts[k].force);
    }
  }
  // The last snapshot is the final state, in id order.
  const Snapshot last = read_snapshot(one, 3), now = snapshot_of(a);
  EXPECT_EQ(last.position, now.position);
  EXPECT_EQ(last.intruder_position[0], a.intruder_unwrapped_x());
  EXPECT_EQ(last.contacts.size(), contact_network(a).size());
}

TEST(RunDriver, AStopRequestEndsAtACheckpointThatAResumeContinues) {
  TempDir tmp;
  const std::string ref = tmp.file("ref.h5"), path = tmp.file("stopped.h5");
  System a = fresh();
  run_new(a, ref, schedule(600));

  DriverSchedule d = schedule(600);
  d.checkpoint_every = 0;  // timed (every 600 s): the stop's checkpoint is the only one
  System b = fresh();
  int asked = 0;
  DriverHooks hooks;
  hooks.stop_requested = [&] { return ++asked == 25 ? 15 : 0; };  // after the 25th stretch of 10 steps
  const DriverResult r = run_new(b, path, d, hooks);
  EXPECT_EQ(r.end, DriverResult::End::Stopped);
  EXPECT_EQ(r.stop, 15);
  EXPECT_EQ(r.step, 250);
  const RunRecord rec = read_run(path);
  EXPECT_EQ(rec.status.steps_done, 250);
  EXPECT_FALSE(rec.status.complete);
  EXPECT_EQ(rec.status.state_hash, hash_hex(b.hash()));
  ASSERT_EQ(rec.checkpoints.size(), 1u);
  EXPECT_EQ(rec.checkpoints[0].step, 250);
  EXPECT_EQ(rec.step.size(), 26u);  // 0, 10, ..., 250

  std::optional<System> c;
  const DriverResult rc = resume(path, d, c);
  EXPECT_EQ(rc.end, DriverResult::End::Complete);
  EXPECT_EQ(c->hash(), a.hash());
  EXPECT_EQ(read_run(path).step, read_run(ref).step);
  EXPECT_EQ(read_run(path).status.state_hash, read_run(ref).status.state_hash);
}

// Grains placed at random, not relaxed: overlaps near a grain diameter.
System overlapping() {
  const EngineParams p = params();
  auto [g, in] = random_placement(p.cylinder, grain_count(0.6, p.cylinder.radius, p.cylinder.length, 1.5), 1.5, 9);
  return System(p, std::move(g), in);
}

TEST(RunDriver, AHealthFaultStopsWithTheReasonBeforeAnyCheckpoint) {
  TempDir tmp;
  const std::string path = tmp.file("fault.h5");
  System s = overlapping();
  ASSERT_GT(max_overlap(s), 0.1);
  DriverSchedule d = schedule(600);
  d.max_overlap = 0.05;
  const DriverResult r = run_new(s, path, d);
  EXPECT_EQ(r.end, DriverResult::End::Fault);
  EXPECT_EQ(r.step, 10);  // the first sample
  EXPECT_NE(r.fault.find("exceeds engine.max_overlap = 0.05"), std::string::npos) << r.fault;
  EXPECT_NE(r.fault.find("no checkpoint had been written"), std::string::npos) << r.fault;
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RunDriver, AHealthFaultAfterACheckpointLeavesThatCheckpoint) {
  TempDir tmp;
  const std::string path = tmp.file("fault.h5");
  System s = overlapping();
  DriverSchedule d = schedule(100);
  d.max_overlap = 2.0;  // the first part runs
  EXPECT_EQ(run_new(s, path, d).end, DriverResult::End::Complete);
  ASSERT_GT(max_overlap(s), 0.1);
  const std::string hash = read_run(path).status.state_hash;

  d = schedule(600);
  d.max_overlap = 0.05;
  std::optional<System> c;
  const DriverResult r = resume(path, d, c);
  EXPECT_EQ(r.end, DriverResult::End::Fault);
  EXPECT_EQ(r.step, 110);
  EXPECT_NE(r.fault.find("exceeds engine.max_overlap"), std::string::npos) << r.fault;
  EXPECT_NE(r.fault.find(path + " keeps the last good checkpoint (step 100)"), std::string::npos) << r.fault;
  const RunRecord rec = read_run(path);
  EXPECT_EQ(rec.status.steps_done, 100);
  EXPECT_EQ(rec.status.state_hash, hash);
  EXPECT_EQ(rec.step.size(), 11u);
}

}  // namespace
}  // namespace gd
