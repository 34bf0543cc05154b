#include "analyze_command.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "atomic_file.hpp"
#include "config.hpp"
#include "displacement.hpp"
#include "frame.hpp"
#include "h5.hpp"
#include "provenance.hpp"
#include "run_file.hpp"
#include "spectrum.hpp"
#include "summary.hpp"
#include "xdmf.hpp"

namespace gd {

CLI::App* add_analyze_subcommand(CLI::App& app, AnalyzeArgs& a) {
  auto* c = app.add_subcommand(
      "analyze",
      "steady-state V with its error, <F_c> and the models' drag, from a run file; on request the "
      "displacement distribution, the velocity spectrum, the stick-slip intervals, an XDMF file and an "
      "analysis file (HDF5)");
  c->add_option("RUN", a.run_file, "run file (HDF5) written by granudrag run")->required();
  c->add_flag("--json", a.json, "print one JSON object (fields of DESIGN.md, plus pdf/spectrum/segments)");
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
  return c;
}

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "null"; }

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    o += ch;
  }
  return o + "\"";
}

// A JSON object of key/value pairs (values already encoded), indented under the summary.
struct JsonObject {
  std::vector<std::pair<std::string, std::string>> items;
  void add(const std::string& k, const std::string& v) { items.emplace_back(k, v); }
  void add(const std::string& k, double v) { add(k, num(v)); }
  void add(const std::string& k, std::size_t v) { add(k, std::to_string(v)); }
  void add(const std::string& k, bool v) { add(k, std::string(v ? "true" : "false")); }
  void add_text(const std::string& k, const std::string& v) { add(k, quoted(v)); }
  std::string str() const {
    std::string o = "{\n";
    for (std::size_t i = 0; i < items.size(); ++i)
      o += fmt::format("    \"{}\": {}{}\n", items[i].first, items[i].second, i + 1 < items.size() ? "," : "");
    return o + "  }";
  }
};

struct SpectrumResult {
  Psd psd;
  std::vector<double> acf;  // rho(k), k = 0..segment
  double dt = 0;
  double tau_samples = 0;
  double peak_frequency = 0;
};

void write_summary(hid_t f, const RunSummary& s, const std::string& run_file) {
  h5::Handle g = h5::create_group(f, "summary");
  const RunStatus& t = s.status;
  auto i64 = [](auto v) { return std::int64_t(v); };
  h5::set_attr(g, "source", run_file);
  h5::set_attr(g, "phi", t.phi);
  h5::set_attr(g, "D", t.diameter);
  h5::set_attr(g, "N", i64(t.n));
  h5::set_attr(g, "F_ex", t.force);
  h5::set_attr(g, "V", s.V.mean);
  h5::set_attr(g, "V_err", s.V.error);
  h5::set_attr(g, "V_err_converged", i64(s.V.converged));
  h5::set_attr(g, "V_lab", s.V_lab.mean);
  h5::set_attr(g, "V_lab_err", s.V_lab.error);
  h5::set_attr(g, "frame", std::string("packing (V relative to the grains' centre of mass)"));
  h5::set_attr(g, "com_source", s.com_source);
  h5::set_attr(g, "F_c", s.Fc.mean);
  h5::set_attr(g, "F_c_err", s.Fc.error);
  h5::set_attr(g, "steps", i64(t.steps_done));
  h5::set_attr(g, "steps_total", i64(t.steps_total));
  h5::set_attr(g, "complete", i64(t.complete));
  h5::set_attr(g, "threads", i64(t.threads));
  h5::set_attr(g, "wall_seconds", t.wall_seconds);
  h5::set_attr(g, "steps_per_second", t.wall_seconds > 0 ? double(t.steps_done) / t.wall_seconds : 0.0);
  h5::set_attr(g, "state_hash", t.state_hash);
  h5::set_attr(g, "samples", i64(s.samples));
  h5::set_attr(g, "record_ok", i64(s.record_ok));
  h5::set_attr(g, "steady_from_step", i64(s.steady_from_step));
  h5::set_attr(g, "steady_from_time", s.steady_from_time);
  h5::set_attr(g, "steady_from_travel", s.steady_from_travel);
  h5::set_attr(g, "steady_samples", i64(s.steady_samples));
  h5::set_attr(g, "zeta", s.zeta);
  h5::set_attr(g, "k", s.k);
  h5::set_attr(g, "restitution", s.models.restitution);
  h5::set_attr(g, "collision_model_F", s.models.collision);
  h5::set_attr(g, "linear_law_F", s.models.linear);
  h5::set_attr(g, "restitution_intruder", s.models.restitution_intruder);
  h5::set_attr(g, "collision_model_F_intruder_e", s.models.collision_intruder);
  h5::set_attr(g, "linear_law_F_intruder_e", s.models.linear_intruder);
  h5::set_attr(g, "method", std::string("steady state by MSER-5 on the interval velocities; errors by block "
                                        "averaging (Flyvbjerg-Petersen plateau)"));
}

void write_pdf(hid_t f, const DisplacementStats& d) {
  h5::Handle g = h5::create_group(f, "pdf");
  h5::write(g, "bin_edges", d.pdf.edges);
  h5::write(g, "density", d.pdf.density);
  h5::write(g, "gaussian", d.gaussian);
  h5::set_attr(g, "lag", d.lag);
  h5::set_attr(g, "lag_samples", std::int64_t(d.lag_samples));
  h5::set_attr(g, "count", std::int64_t(d.count));
  h5::set_attr(g, "mean", d.mean.value);
  h5::set_attr(g, "mean_err", d.mean.error);
  h5::set_attr(g, "variance", d.variance.value);
  h5::set_attr(g, "variance_err", d.variance.error);
  h5::set_attr(g, "skewness", d.skewness.value);
  h5::set_attr(g, "skewness_err", d.skewness.error);
  h5::set_attr(g, "excess_kurtosis", d.excess_kurtosis.value);
  h5::set_attr(g, "excess_kurtosis_err", d.excess_kurtosis.error);
  h5::set_attr(g, "errors_converged", std::int64_t(d.errors_converged));
  h5::set_attr(g, "blocks", std::int64_t(d.blocks));
  h5::set_attr(g, "block_length", std::int64_t(d.block_length));
  h5::set_attr(g, "correlation_time_samples", d.correlation_time);
  h5::set_attr(g, "bin_rule", d.pdf.rule);
  h5::set_attr(g, "error_method", std::string(kJackknifeMethod));
  h5::set_attr(g, "definitions", std::string(kMomentDefinitions));
  h5::set_attr(g, "density_normalisation", std::string("count / (n bin width): integrates to 1; gaussian = "
                                                       "bin average of the normal with the same mean and variance"));
}

void write_spectrum(hid_t f, const SpectrumResult& r) {
  const Psd& p = r.psd;
  h5::Handle g = h5::create_group(f, "spectrum");
  h5::write(g, "frequency", p.frequency);
  h5::write(g, "psd", p.psd);
  h5::set_attr(g, "window", std::string(window_name(p.window)));
  h5::set_attr(g, "segment_length", double(p.segment) * r.dt);
  h5::set_attr(g, "segment_samples", std::int64_t(p.segment));
  h5::set_attr(g, "segments", std::int64_t(p.segments));
  h5::set_attr(g, "overlap", 0.5);
  h5::set_attr(g, "df", p.df);
  h5::set_attr(g, "variance", p.variance);
  h5::set_attr(g, "psd_integral", p.integral);
  h5::set_attr(g, "peak_frequency", r.peak_frequency);
  h5::set_attr(g, "signal", std::string("v_x of the intruder, steady state"));
  h5::set_attr(g, "normalisation",
               std::string("one-sided; each segment's mean removed; sum(psd) df = the segment-averaged "
                           "variance, an estimate of the variance of v_x"));
  h5::Handle a = h5::create_group(f, "autocorrelation");
  std::vector<double> lag(r.acf.size());
  for (std::size_t k = 0; k < lag.size(); ++k) lag[k] = double(k) * r.dt;
  h5::write(a, "lag", lag);
  h5::write(a, "value", r.acf);
  h5::set_attr(a, "integrated_time", r.tau_samples * r.dt);
  h5::set_attr(a, "integrated_time_samples", r.tau_samples);
  h5::set_attr(a, "definition", std::string("rho(k) = C(k)/C(0), C(k) the mean of the n-k products "
                                            "(v_i - <v>)(v_{i+k} - <v>); by FFT, zero-padded"));
}

void write_segments(hid_t f, const Segmentation& s, const SegmentRule& rule) {
  h5::Handle g = h5::create_group(f, "segments");
  std::vector<double> start, end, disp, dur;
  for (const Interval& v : s.intervals)
    start.push_back(v.start), end.push_back(v.end), disp.push_back(v.displacement), dur.push_back(v.end - v.start);
  h5::write(g, "start", start);
  h5::write(g, "end", end);
  h5::write(g, "displacement", disp);
  h5::write(g, "duration", dur);
  h5::set_attr(g, "rule", rule.describe());
  h5::set_attr(g, "scale", std::string(scale_name(rule.scale)));
  h5::set_attr(g, "scale_value", s.scale);
  h5::set_attr(g, "on_factor", rule.on_factor);
  h5::set_attr(g, "off_factor", rule.off_factor);
  h5::set_attr(g, "on", s.on);
  h5::set_attr(g, "off", s.off);
  h5::set_attr(g, "smooth", rule.smooth);
  h5::set_attr(g, "smooth_samples", std::int64_t(s.window));
  h5::set_attr(g, "min_duration", rule.min_duration);
  h5::set_attr(g, "min_gap", rule.min_gap);
  h5::set_attr(g, "count", std::int64_t(s.intervals.size()));
  h5::set_attr(g, "active_fraction", s.active_fraction);
  h5::set_attr(g, "mean_duration", s.mean_duration);
  h5::set_attr(g, "mean_displacement", s.mean_displacement);
  for (auto [name, h] : {std::pair<const char*, const Histogram*>{"duration_histogram", &s.durations},
                         std::pair<const char*, const Histogram*>{"displacement_histogram", &s.displacements}}) {
    h5::Handle hg = h5::create_group(g, name);
    h5::write(hg, "bin_edges", h->edges);
    h5::write(hg, "density", h->density);
    h5::set_attr(hg, "bin_rule", h->rule);
  }
}

// The summary's JSON object with more keys appended before its closing brace.
std::string extend_json(std::string j, const std::vector<std::pair<std::string, std::string>>& more) {
  if (more.empty()) return j;
  const std::size_t close = j.rfind('}');
  std::size_t last = j.find_last_not_of(" \n", close - 1);
  if (close == std::string::npos || last == std::string::npos) throw std::logic_error("summary JSON malformed");
  j.erase(last + 1);
  for (const auto& [k, v] : more) j += fmt::format(",\n  \"{}\": {}", k, v);
  return j + "\n}\n";
}

int run_analysis(const AnalyzeArgs& a) {
  // Refuse an existing output before any work.
  std::optional<AtomicFile> out;
  if (!a.output.empty()) out.emplace(a.output, a.force ? Overwrite::Allow : Overwrite::Refuse);
  const bool all = !a.output.empty() && !a.pdf && !a.spectrum && !a.segments;
  const bool do_pdf = a.pdf || all, do_spectrum = a.spectrum || all, do_segments = a.segments || all;

  const RunRecord r = read_run(a.run_file);
  const Config c = parse_config(r.config_toml, a.run_file + ":/parameters/config");
  const Frames frames = intruder_frames(r, c.drive.counterforce);
  const RunSummary s = summarize(r, frames, c.output.sample_every, c.contact.k, c.contact.zeta);
  const IntruderTrack& track = a.frame == "lab" ? frames.lab : frames.packing;
  // The steady state: the samples from the summary's first steady step on.
  const std::size_t i0 =
      std::size_t(std::lower_bound(r.step.begin(), r.step.end(), s.steady_from_step) - r.step.begin());
  const std::span<const double> t = std::span<const double>(r.time).subspan(std::min(i0, r.time.size()));
  const std::span<const double> x = std::span<const double>(track.x).subspan(std::min(i0, track.x.size()));
  const std::span<const double> vx = std::span<const double>(track.vx).subspan(std::min(i0, track.vx.size()));
  if ((do_pdf || do_spectrum || do_segments) && t.size() < 32)
    throw std::invalid_argument(fmt::format("{}: only {} steady-state samples: run longer", a.run_file, t.size()));
  const double dt = t.size() > 1 ? (t.back() - t.front()) / double(t.size() - 1) : 0.0;

  std::optional<DisplacementStats> pdf;
  if (do_pdf) pdf = displacement_stats(t, x, a.lag, a.bins);

  std::optional<SpectrumResult> spec;
  if (do_spectrum) {
    SpectrumResult sr;
    sr.dt = dt;
    std::size_t L = 0;
    if (a.segment_length > 0) {
      L = std::size_t(std::llround(a.segment_length / dt));
      if (L < 2)
        throw std::invalid_argument(fmt::format("--segment-length {} is shorter than 2 sampling intervals ({})",
                                                a.segment_length, dt));
    } else {
      L = 2;
      while (2 * L <= t.size() / 8) L *= 2;
    }
    sr.psd = welch_psd(vx, dt, {L, a.window == "rectangular" ? Window::Rectangular : Window::Hann});
    sr.acf = autocorrelation(vx, L);
    sr.tau_samples = integrated_time(vx);
    std::size_t peak = 1;
    for (std::size_t k = 1; k < sr.psd.psd.size(); ++k)
      if (sr.psd.psd[k] > sr.psd.psd[peak]) peak = k;
    sr.peak_frequency = sr.psd.psd.size() > 1 ? sr.psd.frequency[peak] : 0.0;
    // Segments of a few correlation times lose the slow part of the signal with their
    // means: the spectrum then holds a small share of the variance.
    if (double(L) < 10 * sr.tau_samples) {
      std::fflush(stdout);
      fmt::print(stderr,
                 "granudrag: warning: the spectrum's segments ({:g} time units) are shorter than 10 integrated "
                 "correlation times of v_x ({:.3g}): its integral is {:.0f}% of the variance of v_x; a longer "
                 "run or --segment-length resolves the slow motion\n",
                 double(L) * dt, sr.tau_samples * dt, 100 * sr.psd.integral / sr.psd.variance);
    }
    spec = std::move(sr);
  }

  std::optional<Segmentation> seg;
  SegmentRule rule = a.rule;
  rule.scale = a.scale == "median" ? SegmentRule::Scale::MedianSpeed : SegmentRule::Scale::MeanVelocity;
  if (do_segments) seg = segment(t, x, vx, s.V.mean, rule);

  long xdmf_frames = -1;
  if (a.xdmf) xdmf_frames = write_xdmf(a.run_file, a.force ? Overwrite::Allow : Overwrite::Refuse);

  if (out) {
    {
      h5::Handle f = h5::create_file(out->temp_path());
      h5::set_attr(f, "creator", std::string("granudrag ") + GRANUDRAG_VERSION);
      h5::set_attr(f, "source", a.run_file);
      write_summary(f, s, a.run_file);
      h5::Handle g = h5::create_group(f, "series");
      h5::write(g, "time", t.data(), {hsize_t(t.size())});
      h5::write(g, "x", x.data(), {hsize_t(x.size())});
      h5::write(g, "vx", vx.data(), {hsize_t(vx.size())});
      h5::set_attr(g, "what", std::string("the intruder's steady-state samples: time, unwrapped x, v_x"));
      h5::set_attr(g, "frame", a.frame);
      if (pdf) write_pdf(f, *pdf);
      if (spec) write_spectrum(f, *spec);
      if (seg) write_segments(f, *seg, rule);
      Provenance prov = current_provenance(omp_get_max_threads());
      prov.inputs.emplace_back(a.run_file, file_hash(a.run_file));
      write_provenance(f, prov);
      h5::flush(f);
    }
    out->commit();
  }

  if (a.json) {
    std::vector<std::pair<std::string, std::string>> more;
    if (pdf) {
      JsonObject o;
      o.add_text("frame", a.frame);
      o.add("lag", pdf->lag);
      o.add("lag_samples", pdf->lag_samples);
      o.add("count", pdf->count);
      o.add("mean", pdf->mean.value);
      o.add("mean_err", pdf->mean.error);
      o.add("variance", pdf->variance.value);
      o.add("variance_err", pdf->variance.error);
      o.add("skewness", pdf->skewness.value);
      o.add("skewness_err", pdf->skewness.error);
      o.add("excess_kurtosis", pdf->excess_kurtosis.value);
      o.add("excess_kurtosis_err", pdf->excess_kurtosis.error);
      o.add("errors_converged", pdf->errors_converged);
      o.add("blocks", pdf->blocks);
      o.add("block_length", pdf->block_length);
      o.add("bins", pdf->pdf.density.size());
      o.add_text("bin_rule", pdf->pdf.rule);
      o.add_text("error_method", kJackknifeMethod);
      o.add_text("definitions", kMomentDefinitions);
      more.emplace_back("pdf", o.str());
    }
    if (spec) {
      const Psd& p = spec->psd;
      JsonObject o;
      o.add_text("signal", "v_x");
      o.add_text("frame", a.frame);
      o.add_text("window", window_name(p.window));
      o.add("segment_length", double(p.segment) * spec->dt);
      o.add("segment_samples", p.segment);
      o.add("segments", p.segments);
      o.add("overlap", 0.5);
      o.add("df", p.df);
      o.add("f_nyquist", 0.5 / spec->dt);
      o.add("variance", p.variance);
      o.add("psd_integral", p.integral);
      o.add("peak_frequency", spec->peak_frequency);
      o.add("vx_integrated_autocorrelation_time", spec->tau_samples * spec->dt);
      o.add_text("normalisation", "one-sided; sum(psd) df = the segment-averaged variance of v_x (each segment's mean removed), "
                                   "which estimates the variance when segments are much longer than tau_int");
      more.emplace_back("spectrum", o.str());
    }
    if (seg) {
      JsonObject o;
      o.add_text("frame", a.frame);
      o.add("count", seg->intervals.size());
      o.add("mean_duration", seg->mean_duration);
      o.add("mean_displacement", seg->mean_displacement);
      o.add("active_fraction", seg->active_fraction);
      o.add("on", seg->on);
      o.add("off", seg->off);
      o.add_text("rule", rule.describe());
      more.emplace_back("segments", o.str());
    }
    fmt::print("{}", extend_json(to_json(s), more));
  } else {
    fmt::print("{}", to_text(s));
    if (pdf) {
      const DisplacementStats& d = *pdf;
      fmt::print("P(dx) over lag {} ({} samples), {} displacements, {} bins ({}):\n", d.lag, d.lag_samples, d.count,
                 d.pdf.density.size(), d.pdf.rule);
      fmt::print("  mean {:.6g} +- {:.2g}, variance {:.6g} +- {:.2g}\n", d.mean.value, d.mean.error, d.variance.value,
                 d.variance.error);
      fmt::print("  skewness k3/k2^1.5 = {:.4g} +- {:.2g}, excess kurtosis k4/k2^2 - 3 = {:.4g} +- {:.2g}{}\n",
                 d.skewness.value, d.skewness.error, d.excess_kurtosis.value, d.excess_kurtosis.error,
                 d.errors_converged ? "" : "  (errors not converged: run longer)");
      fmt::print("  errors: block jackknife, {} blocks of {} samples (10 x tau_int = {:.1f})\n", d.blocks,
                 d.block_length, d.correlation_time);
    }
    if (spec) {
      const Psd& p = spec->psd;
      fmt::print("PSD of v_x: Welch, {} window, {} segments of {:.6g} ({} samples), 50% overlap; df = {:.4g}\n",
                 window_name(p.window), p.segments, double(p.segment) * spec->dt, p.segment, p.df);
      fmt::print("  integral {:.6g} vs variance {:.6g}; peak at f = {:.4g}; tau_int(v_x) = {:.4g}\n", p.integral,
                 p.variance, spec->peak_frequency, spec->tau_samples * spec->dt);
    }
    if (seg)
      fmt::print("active intervals: {}, mean duration {:.4g}, mean displacement {:.4g}, active fraction {:.3f}\n  rule: {}\n",
                 seg->intervals.size(), seg->mean_duration, seg->mean_displacement, seg->active_fraction,
                 rule.describe());
  }
  if (xdmf_frames >= 0)
    std::fprintf(stderr, "wrote %s (%ld snapshots)\n", xdmf_path(a.run_file).c_str(), xdmf_frames);
  if (out) std::fprintf(stderr, "wrote %s\n", a.output.c_str());
  return 0;
}

}  // namespace

int analyze_command(const AnalyzeArgs& a) {
  try {
    return run_analysis(a);
  } catch (const std::invalid_argument& e) {
    // A lag, segment or rule that does not fit the run, or a frame that cannot be found: bad input.
    std::fprintf(stderr, "granudrag: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace gd
