#include "cli/analyze_command.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <optional>
#include <stdexcept>

#include "analysis/analysis_file.hpp"
#include "io/atomic_file.hpp"
#include "analysis/fields.hpp"
#include "cli/packing_structure.hpp"
#include "io/run_file.hpp"
#include "analysis/run_settings.hpp"
#include "io/xdmf.hpp"

namespace gd {

CLI::App* add_analyze_subcommand(CLI::App& app, AnalyzeArgs& a) {
  auto* c = app.add_subcommand(
      "analyze",
      "steady-state V with its error, <F_c> and the models' drag, from a run file; on request the "
      "displacement distribution, the velocity spectrum, the stick-slip intervals, an XDMF file and an "
      "analysis file (HDF5)");
  c->add_option("RUN", a.run_file, "run file (HDF5) written by granudrag run");
  c->add_flag("--json", a.json,
              "print one JSON object (the fields of --fields: the summary's at the top level, then pdf, "
              "spectrum, autocorrelation, segments where computed)");
  c->add_flag("--fields", a.fields,
              "list the analysis output's fields (name, type, unit, frame, description) and exit; with --json "
              "as a JSON array");
  c->add_flag("--pdf", a.pdf,
              "displacement distribution P(dx) over --lag: histogram, mean, variance, skewness and excess "
              "kurtosis with block-jackknife errors");
  c->add_option("--lag", a.lag, "lag of the displacements, time units; a multiple of the sampling interval")
      ->capture_default_str();
  c->add_option("--bins", a.bins, "histogram bins (0: Freedman-Diaconis)")->capture_default_str();
  c->add_flag("--spectrum", a.spectrum,
              "power spectral density of v_x (Welch, 50% overlap; integral = variance) and its autocorrelation");
  c->add_option("--segment-length", a.segment_length,
                "Welch segment length, time units (0: the largest power of two <= 1/8 of the series)")
      ->capture_default_str();
  c->add_option("--window", a.window, "Welch window")->check(CLI::IsMember({"hann", "rectangular"}))->capture_default_str();
  c->add_flag("--segments", a.segments, "stick-slip segmentation into active (hopping) intervals");
  c->add_option("--scale", a.scale, "threshold unit: V (mean velocity) or median (median |v_x|)")
      ->check(CLI::IsMember({"V", "median"}))
      ->capture_default_str();
  c->add_option("--on", a.rule.on_factor, "an interval starts where smoothed v_x > ON x scale")->capture_default_str();
  c->add_option("--off", a.rule.off_factor, "and extends over the samples with smoothed v_x > OFF x scale")
      ->capture_default_str();
  c->add_option("--smooth", a.rule.smooth, "moving-average window of v_x, time units")->capture_default_str();
  c->add_option("--min-duration", a.rule.min_duration, "drop intervals shorter than this, time units")
      ->capture_default_str();
  c->add_option("--min-gap", a.rule.min_gap, "merge intervals closer than this, time units")->capture_default_str();
  c->add_option("--frame", a.frame,
                "frame of P(dx), the spectrum and the segments: packing (relative to the grains' centre "
                "of mass) or lab")
      ->check(CLI::IsMember({"packing", "lab"}))
      ->capture_default_str();
  c->add_flag("--xdmf", a.xdmf, "write RUN.xdmf beside the run file (snapshots for ParaView/VisIt)");
  c->add_option("-o,--output", a.output,
                "analysis file to write (HDF5): the summary, the series and everything computed; "
                "without --pdf/--spectrum/--segments all three are computed");
  c->add_flag("--force", a.force, "replace output files that exist");
  c->add_flag("--profile", a.profile,
              "RUN is a packing file (granudrag pack): its radial profile phi(rho), the core's and the "
              "whole cylinder's phi, contact number, energy and bond-orientational order (Q6)");
  c->add_option("--bin-width", a.bin_width, "--profile: width of the radial shells, grain diameters")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--core-margin", a.core_margin,
                "--profile: the core is rho < (wall's surface - this), grain diameters")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return c;
}

namespace {

int run_analysis(const AnalyzeArgs& a) {
  // Refuse an existing output before any work.
  std::optional<AtomicFile> out;
  if (!a.output.empty()) out.emplace(a.output, a.force ? Overwrite::Allow : Overwrite::Refuse);
  // -o alone computes and writes all three.
  const bool all = !a.output.empty() && !a.pdf && !a.spectrum && !a.segments;
  AnalysisRequest q;
  q.pdf = a.pdf || all;
  q.lag = a.lag;
  q.bins = a.bins;
  q.spectrum = a.spectrum || all;
  q.segment_length = a.segment_length;
  q.window = a.window == "rectangular" ? Window::Rectangular : Window::Hann;
  q.segments = a.segments || all;
  q.rule = a.rule;
  q.rule.scale = a.scale == "median" ? SegmentRule::Scale::MedianSpeed : SegmentRule::Scale::MeanVelocity;
  q.frame = a.frame;

  // -o alone asks for all three: an intruder at rest then gets the other two.
  q.segments_optional = all;

  const RunRecord r = read_run(a.run_file);
  const RunAnalysis result = analyze_run(r, run_settings(r, a.run_file), q, a.run_file);
  for (const std::string& w : result.warnings) fmt::print(stderr, "granudrag: warning: {}\n", w);
  long xdmf_frames = -1;
  if (a.xdmf) xdmf_frames = write_xdmf(a.run_file, a.force ? Overwrite::Allow : Overwrite::Refuse);
  if (out) write_analysis_file(result, *out);
  fmt::print("{}", a.json ? analysis_json_text(result) : analysis_text(result));
  if (xdmf_frames >= 0)
    std::fprintf(stderr, "wrote %s (%ld snapshots)\n", xdmf_path(a.run_file).c_str(), xdmf_frames);
  if (out) std::fprintf(stderr, "wrote %s\n", a.output.c_str());
  return 0;
}

}  // namespace

int analyze_command(const AnalyzeArgs& a) {
  try {
    if (a.fields) {
      fmt::print("{}", a.json ? fields_json_text() : fields_text());
      return 0;
    }
    if (a.run_file.empty()) {
      std::fprintf(stderr, "granudrag: error: analyze: RUN is required (a run file, or a packing file with --profile)\n");
      return 2;
    }
    if (a.profile) return packing_structure_command(a.run_file, a.bin_width, a.core_margin, a.json);
    return run_analysis(a);
  } catch (const std::invalid_argument& e) {
    // A lag, segment or rule that does not fit the run, or a frame that cannot be found: bad input.
    std::fprintf(stderr, "granudrag: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace gd
