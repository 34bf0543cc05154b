// src/cli/main.cpp: the `granudrag` command line; one subcommand per job.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "config/config.hpp"
#include "cli/analyze_command.hpp"
#include "cli/config_command.hpp"
#include "cli/drag_table_command.hpp"
#include "cli/export_lammps.hpp"
#include "io/h5.hpp"
#include "cli/pack_command.hpp"
#include "cli/run_command.hpp"
#include "cli/verify_command.hpp"

namespace {
// Exit codes: 0 success, 1 runtime failure, 2 bad input (command line, config, files that
// cannot be read, or written where they may not be), 3 a run stopped by a numerical fault,
// 130 / 143 a run stopped by SIGINT / SIGTERM (after a checkpoint).
constexpr int kBadInput = 2;
constexpr int kNumericalFault = 3;  // a run stopped by NaN, an escaped grain or a huge overlap
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granudrag: drag on an intruder pulled through a frictionless granular packing"};
  app.set_version_flag("--version", std::string("granudrag ") + GRANUDRAG_VERSION);
  app.require_subcommand(1);

  std::string config_path;
  std::vector<std::string> overrides;
  std::string out_path;
  bool force = false;
  auto* pack = app.add_subcommand(
      "pack", "make a packing at the config's phi (random placement, FIRE with the intruder held)");
  pack->add_option("CONFIG", config_path, "TOML config file")->required();
  pack->add_option("-o,--output", out_path, "packing file to write (HDF5)")->required();
  pack->add_option("--set", overrides, "override a key: section.key=value (repeatable)");
  pack->add_flag("--force", force, "replace the output file if it exists");

  gd::RunOptions run_opts;
  auto* run = app.add_subcommand("run", "pull the intruder through a packing and record the run (HDF5)");
  run->add_option("CONFIG", config_path, "TOML config file")->required();
  run->add_option("-o,--output", run_opts.output, "run file to write (HDF5; also the checkpoint)")->required();
  run->add_option("--set", overrides, "override a key: section.key=value (repeatable)");
  auto* resume = run->add_flag("--resume", run_opts.resume, "continue the run in the output file from its last checkpoint");
  run->add_flag("--force", run_opts.force, "replace the output file if it exists")->excludes(resume);

  std::string export_in;
  bool export_force = false;
  auto* export_lmp = app.add_subcommand("export-lammps", "write a packing as a LAMMPS data file (atom_style sphere)");
  export_lmp->add_option("PACK", export_in, "packing file (HDF5, from `granudrag pack`)")->required();
  export_lmp->add_option("-o,--output", out_path, "LAMMPS data file to write")->required();
  export_lmp->add_flag("--force", export_force, "replace the output file if it exists");

  gd::AnalyzeArgs analyze_args;
  auto* analyze = gd::add_analyze_subcommand(app, analyze_args);

  gd::DragTableArgs drag_args;
  auto* drag_table = gd::add_drag_table_subcommand(app, drag_args);

  gd::VerifyArgs verify_args;
  auto* verify = gd::add_verify_subcommand(app, verify_args);

  gd::ConfigArgs config_args;
  auto* config = gd::add_config_subcommand(app, config_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  }
  try {
    if (*pack) return gd::pack_command(gd::load_config(config_path, overrides), out_path, force, argc, argv);
    if (*run) return gd::run_command(gd::load_config(config_path, overrides), run_opts, argc, argv);
    if (*export_lmp) return gd::export_lammps_command(export_in, out_path, export_force);
    if (*analyze) return gd::analyze_command(analyze_args);
    if (*drag_table) return gd::drag_table_command(drag_args, argc, argv);
    if (*verify) return gd::verify_command(verify_args, argc, argv);
    if (*config) return gd::config_command(config_args);
  } catch (const std::exception& e) {
    // What was printed goes first: in a log that holds both streams the error then stands
    // at the end, after the report it belongs to (stdout is buffered when redirected).
    std::fflush(stdout);
    std::fprintf(stderr, "granudrag: error: %s\n", e.what());
    if (dynamic_cast<const gd::NumericalFault*>(&e)) return kNumericalFault;
    const bool bad_input = dynamic_cast<const gd::ConfigError*>(&e) || dynamic_cast<const gd::h5::IoError*>(&e);
    return bad_input ? kBadInput : 1;
  }
  return 0;
}
