// src/io/run_file.hpp: the record of a run, one HDF5 file in an H5MD-style layout, its
// records as plain data and the reader (no engine: HDF5 and the data types only; the writer
// is run_writer.hpp):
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
// The file is the checkpoint (run_writer.hpp): it is rewritten atomically (copy, append, rename) at each
// checkpoint and at the end, so after a crash it holds every record up to the last
// checkpoint exactly once and the state to resume from.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "kernels/particles.hpp"
#include "io/provenance.hpp"
#include "sim/restart_state.hpp"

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

// A contact of a snapshot: the ids of the two bodies (0 = the intruder) and k delta.
struct ContactRecord {
  std::int32_t i = 0, j = 0;
  double force = 0;
};

struct Snapshot {
  long step = 0;
  double time = 0;
  std::vector<double> position, velocity;  // N x 3, grains in id order
  double intruder_position[3] = {0, 0, 0}, intruder_velocity[3] = {0, 0, 0};
  std::vector<ContactRecord> contacts;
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
  std::string force_path;    // kForcePath (system.hpp)
};

// A row of /checkpoints.
struct CheckpointRecord {
  long step = 0;
  std::uint64_t state_hash = 0;
  int threads = 0;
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
// Every reader throws h5::IoError naming the file when it is not a run file or is damaged.
RunRecord read_run(const std::string& path);
RestartState read_restart(const std::string& path);
// The snapshots (/particles, /contacts): how many, and frame f (0-based) whole, with its
// contacts, read without the other frames.
long snapshot_count(const std::string& path);
Snapshot read_snapshot(const std::string& path, long frame);

}  // namespace gd
