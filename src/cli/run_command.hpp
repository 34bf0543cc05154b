// src/cli/run_command.hpp: `granudrag run CONFIG -o RUN.h5 [--resume] [--force]`: pull the
// intruder through a packing and record the run (src/io/run_file.hpp), checkpointing
// into the same file so that a stopped run continues bit for bit.
#pragma once
#include <stdexcept>
#include <string>

#include "config/config.hpp"

namespace gd {

// A run stopped by a numerical fault (exit code 3).
struct NumericalFault : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string output;
  bool resume = false;
  bool force = false;
};

// Exit codes: 0 done, 130 / 143 stopped by SIGINT / SIGTERM after a checkpoint; a
// numerical fault throws NumericalFault (exit 3) without checkpointing.
int run_command(const Config& c, const RunOptions& o, int argc, char** argv);

}  // namespace gd
