// src/cli/drag_table_command.hpp: `granudrag drag-table RUN.h5... -o TABLE.csv [--h5 TABLE.h5]
// [--allow-mixed] [--allow-incomplete] [--force] [--log-window VMIN,VMAX] [--log-c C]`:
// the drag table of an ensemble of runs (src/analysis/drag_table.hpp) and the fits along
// each (phi, D) curve (src/analysis/drag_fit.hpp), printed and written as CSV [and HDF5].
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace gd {

struct DragTableArgs {
  std::vector<std::string> inputs;
  std::string csv, h5;
  bool allow_mixed = false, allow_incomplete = false, force = false;
  std::string log_window;  // "VMIN,VMAX"; empty: the paper's 10^-2.5,10^-1.5
  double log_c = 0.80;
};

// Declares the subcommand and its options on `app`, filling `args`.
CLI::App* add_drag_table_subcommand(CLI::App& app, DragTableArgs& args);
int drag_table_command(const DragTableArgs& args, int argc, char** argv);

}  // namespace gd
