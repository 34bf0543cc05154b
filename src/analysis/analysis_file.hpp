// src/analysis/analysis_file.hpp: the analysis of one run as `granudrag analyze` does it:
// the steady-state summary (summary.hpp) and, on request, the displacement statistics, the
// velocity spectrum and autocorrelation and the stick-slip segments of the steady state;
// their analysis file (HDF5), JSON object and text.
//
// ANALYSIS.h5: the field groups of fields.hpp (/summary, /pdf, /spectrum, /autocorrelation,
// /segments) as attributes, written from the one list, beside their datasets:
//   /series/{time,x,vx}                 the intruder's steady-state series (attr frame)
//   /pdf/{bin_edges,density,gaussian}
//   /spectrum/{frequency,psd}, /autocorrelation/{lag,value} (lag in time units)
//   /segments/{start,end,displacement,duration}, {duration,displacement}_histogram/
//                       {bin_edges,density}
// The Python tools (python/granudrag_tools) read exactly these names.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "analysis/displacement.hpp"
#include "io/run_file.hpp"
#include "analysis/run_settings.hpp"
#include "analysis/segments.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/summary.hpp"

namespace gd {

struct AnalysisRequest {
  bool pdf = false;
  double lag = 0.1;          // time units (the paper's)
  std::size_t bins = 0;      // 0: Freedman-Diaconis
  bool spectrum = false;
  double segment_length = 0;  // time units; 0: the largest power of two <= n/8 samples
  Window window = Window::Hann;
  bool segments = false;
  // Leave the segments out (with a warning) rather than fail where the rule's scale is V
  // and the intruder is at rest (V <= 0): for analyses that ask for everything.
  bool segments_optional = false;
  SegmentRule rule;           // its scale included
  std::string frame = "packing";  // of P(dx), the spectrum and the segments: "packing" or "lab"
};

struct SpectrumResult {
  Psd psd;
  std::vector<double> acf;  // rho(k), k = 0..segment
  double dt = 0;
  double tau_samples = 0;
  double peak_frequency = 0;
};

struct RunAnalysis {
  std::string source;  // the run file
  RunSummary summary;
  std::string frame;
  std::vector<double> time, x, vx;  // the intruder's steady-state samples, in `frame`
  std::optional<DisplacementStats> pdf;
  std::optional<SpectrumResult> spectrum;
  std::optional<Segmentation> segments;
  SegmentRule rule;
  std::vector<std::string> warnings;  // for the user (stderr)
};

// Throws std::invalid_argument where the request does not fit the run (too few steady
// samples, a lag or segment length off the sampling grid) and FrameError (frame.hpp).
RunAnalysis analyze_run(const RunRecord& r, const RunSettings& settings, const AnalysisRequest& q,
                        const std::string& source);

// Fills `out`'s temporary file with the layout above and commits it.
void write_analysis_file(const RunAnalysis& a, AtomicFile& out);

// The JSON object: the summary's fields, then "pdf", "spectrum", "autocorrelation",
// "segments" where computed (fields.hpp).
nlohmann::ordered_json analysis_json(const RunAnalysis& a);
// `analysis_json` as printed: two-space indent, a final newline.
std::string analysis_json_text(const RunAnalysis& a);
// The summary and what was computed, as lines of text.
std::string analysis_text(const RunAnalysis& a);

}  // namespace gd
