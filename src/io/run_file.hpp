// src/io/run_file.hpp: the record of a run, one HDF5 file in an H5MD-style layout:
//
//   /h5md                                 version, creator
//   /parameters/config                    the resolved config (TOML)
//   /provenance                           build, threads, host, command line, inputs
//   /run                                  attributes: phi, D, N, F_ex, steps_done, steps_total,
//                                         complete, wall_seconds, steps_per_second, state_hash
//   /observables/intruder/{position,velocity,contact_force,contact_count}/{step,time,value}
//                                         every output.sample_every steps (position unwrapped)
//   /observables/grains/center_of_mass/{position,velocity}/{step,time,value}
//                                         the grains' mean position (x unwrapped) and velocity,
//                                         at the same steps (absent in files written before it)
//   /particles/grains/{position,velocity}/{step,time,value}   snapshots, (frames, N, 3), id order
//   /particles/intruder/{position,velocity}/{step,time,value} (frames, 3) at the snapshots
//   /contacts/{step,time,count}           per snapshot; its contacts are rows
//                                         [sum(count[:f]), sum(count[:f+1])) of
//   /contacts/{pairs (K, 2) ids, 0 = intruder; normal_force (K), k delta}
//   /restart                              the state to continue from (checkpoint)
//   /checkpoints/{step, state_hash, threads}  one row per checkpoint written (and the end):
//                                         the state hash there and the thread count in
//                                         effect; /run's initial_hash is the hash of the
//                                         state the run started from, force_path its path
//
// The file is the checkpoint: it is rewritten atomically (copy, append, rename) at each
// checkpoint and at the end, so after a crash it holds every record up to the last
// checkpoint exactly once and the state to resume from.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "observables.hpp"
#include "particles.hpp"
#include "provenance.hpp"
#include "system.hpp"

namespace gd {

struct Sample {
  long step = 0;
  double time = 0;
  double pos[3] = {0, 0, 0};  // x unwrapped
  double vel[3] = {0, 0, 0};
  double fc = 0;
  std::int32_t contacts = 0;
  double com_pos[3] = {0, 0, 0};  // the grains' centre of mass, x unwrapped
  double com_vel[3] = {0, 0, 0};
};

struct Snapshot {
  long step = 0;
  double time = 0;
  std::vector<double> position, velocity;  // N x 3, grains in id order
  double intruder_position[3] = {0, 0, 0}, intruder_velocity[3] = {0, 0, 0};
  std::vector<NormalForce> contacts;  // observables.hpp
};

struct RunStatus {
  double phi = 0, diameter = 0, force = 0;
  long n = 0;
  long steps_done = 0, steps_total = 0;
  bool complete = false;
  double wall_seconds = 0;  // time loop only, summed over resumed segments
  std::string state_hash;
  long threads = 0;
  std::string initial_hash;  // of the state at step 0, built from the packing
  std::string force_path;    // engine.strategy
};

// A row of /checkpoints.
struct CheckpointRecord {
  long step = 0;
  std::uint64_t state_hash = 0;
  int threads = 0;
};

class RunWriter {
 public:
  // `path` is the run file. A new run refuses an existing file unless `policy` allows;
  // a resumed run appends to it.
  RunWriter(std::string path, Overwrite policy, bool resume);
  void add(const Sample& s) { samples_.push_back(s); }
  void add(Snapshot s) { snapshots_.push_back(std::move(s)); }
  // Writes the buffered records, the state and the status: a checkpoint. Atomic.
  void commit(const RunStatus& status, const RestartState& state, const std::string& config_toml,
              const Provenance& prov);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  Overwrite policy_;
  bool exists_;  // the file holds earlier records
  bool com_ = true;  // the file records the grains' centre of mass
  std::vector<Sample> samples_;
  std::vector<Snapshot> snapshots_;
};

// Reading, for --resume and for the analysis.
struct RunRecord {
  RunStatus status;
  std::string config_toml;
  Provenance provenance;
  std::vector<long> step;
  std::vector<double> time, x, vx, fc;  // x unwrapped
  std::vector<std::int32_t> contacts;
  // The grains' centre of mass along x (unwrapped) and its velocity, at the same steps;
  // empty where the file predates it (has_com false).
  bool has_com = false;
  double intruder_mass = 0;  // from /restart
  std::vector<double> com_x, com_vx;
  // Empty where the file predates the record of checkpoints.
  std::vector<CheckpointRecord> checkpoints;
};
RunRecord read_run(const std::string& path);
RestartState read_restart(const std::string& path);

}  // namespace gd
