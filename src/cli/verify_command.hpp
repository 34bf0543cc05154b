// src/cli/verify_command.hpp: `granudrag verify RUN.h5 [--to-checkpoint K | --steps N]
// [--threads T] [--packing PACK]`: rebuild a run's initial state from its recorded config
// and packing, run it to a recorded checkpoint (the first by default) and compare the state
// hashes on the way: does this build reproduce the run bit for bit?
#pragma once
#include <CLI/CLI.hpp>

#include <string>

namespace gd {

struct VerifyArgs {
  std::string run_file;
  std::string packing;     // the packing file, where it is not where the run found it
  std::string checkpoint;  // 1-based row of /checkpoints, or "last"; empty: the first
  long steps = -1;         // the recorded checkpoint at this step
  int threads = 0;         // 0: the run's own count
};

CLI::App* add_verify_subcommand(CLI::App& app, VerifyArgs& args);

// Exit codes: 0 reproduced, 1 not reproduced (the first differing checkpoint is named),
// 2 bad input (throws ConfigError / IoError: no such checkpoint, a packing that is not
// the run's).
int verify_command(const VerifyArgs& args, int argc, char** argv);

}  // namespace gd
