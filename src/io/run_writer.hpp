// src/io/run_writer.hpp: writing a run file (run_file.hpp has the layout and the records):
// the records are buffered between checkpoints, and each checkpoint rewrites the file
// atomically (copy, append, rename), so after a crash it holds every record up to the last
// checkpoint exactly once and the state to resume from.
#pragma once
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/provenance.hpp"
#include "sim/restart_state.hpp"
#include "io/run_file.hpp"

namespace gd {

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

}  // namespace gd
