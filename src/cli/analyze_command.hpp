// src/cli/analyze_command.hpp: `granudrag analyze RUN.h5 [--json] [--pdf [--lag TAU]]
// [--spectrum [--segment-length T]] [--segments [rule options]] [--xdmf]
// [-o ANALYSIS.h5 [--force]]`: the steady-state summary (src/analysis/summary.hpp) and, on
// request, the displacement statistics, the velocity spectrum and autocorrelation, the
// stick-slip segments, the XDMF description of the snapshots, and an analysis file.
//
// The analysis itself and the layout of ANALYSIS.h5 are in src/analysis/analysis_file.hpp;
// -o alone (none of --pdf, --spectrum, --segments) computes and writes all three.
// `granudrag analyze PACK.h5 --profile [--bin-width W] [--core-margin M] [--json]`: the
// structure of a packing instead (packing_structure.hpp).
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "analysis/segments.hpp"

namespace gd {

struct AnalyzeArgs {
  std::string run_file;
  bool json = false;
  bool fields = false;  // --fields: list the output schema (fields.hpp) instead
  bool pdf = false;
  double lag = 0.1;          // time units (the paper's)
  std::size_t bins = 0;      // 0: Freedman-Diaconis
  bool spectrum = false;
  double segment_length = 0;  // time units; 0: the largest power of two <= n/8 samples
  std::string window = "hann";
  bool segments = false;
  SegmentRule rule;
  std::string scale = "V";
  bool xdmf = false;
  std::string output;
  std::string frame = "packing";  // of P(dx), the spectrum and the segments
  bool force = false;
  // --profile: the structure of a packing file (packing_structure.hpp) instead of a run.
  bool profile = false;
  double bin_width = 0.1;
  double core_margin = 2.0;
};

// Declares the subcommand and its options on `app`, filling `args`.
CLI::App* add_analyze_subcommand(CLI::App& app, AnalyzeArgs& args);
int analyze_command(const AnalyzeArgs& args);

}  // namespace gd
