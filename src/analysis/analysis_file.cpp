#include "analysis_file.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "frame.hpp"
#include "h5.hpp"
#include "provenance.hpp"

namespace gd {

namespace {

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
  h5::set_attr(g, "V_run", s.V_run.mean);
  h5::set_attr(g, "V_run_err", s.V_run.error);
  h5::set_attr(g, "V_lab_run", s.V_lab_run.mean);
  h5::set_attr(g, "V_lab_run_err", s.V_lab_run.error);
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

}  // namespace

RunAnalysis analyze_run(const RunRecord& r, const RunSettings& settings, const AnalysisRequest& q,
                        const std::string& source) {
  RunAnalysis a;
  a.source = source;
  a.frame = q.frame;
  a.rule = q.rule;
  const Frames frames = intruder_frames(r, settings.counterforce);
  a.summary = summarize(r, frames, settings.sample_every, settings.k, settings.zeta);
  const RunSummary& s = a.summary;
  const IntruderTrack& track = q.frame == "lab" ? frames.lab : frames.packing;
  // The steady state: the samples from the summary's first steady step on.
  const std::size_t i0 =
      std::size_t(std::lower_bound(r.step.begin(), r.step.end(), s.steady_from_step) - r.step.begin());
  a.time.assign(r.time.begin() + std::ptrdiff_t(std::min(i0, r.time.size())), r.time.end());
  a.x.assign(track.x.begin() + std::ptrdiff_t(std::min(i0, track.x.size())), track.x.end());
  a.vx.assign(track.vx.begin() + std::ptrdiff_t(std::min(i0, track.vx.size())), track.vx.end());
  const std::span<const double> t = a.time, x = a.x, vx = a.vx;
  if ((q.pdf || q.spectrum || q.segments) && t.size() < 32)
    throw std::invalid_argument(fmt::format("{}: only {} steady-state samples: run longer", source, t.size()));
  const double dt = t.size() > 1 ? (t.back() - t.front()) / double(t.size() - 1) : 0.0;

  if (q.pdf) a.pdf = displacement_stats(t, x, q.lag, q.bins);

  if (q.spectrum) {
    SpectrumResult sr;
    sr.dt = dt;
    std::size_t L = 0;
    if (q.segment_length > 0) {
      L = std::size_t(std::llround(q.segment_length / dt));
      if (L < 2)
        throw std::invalid_argument(fmt::format("--segment-length {} is shorter than 2 sampling intervals ({})",
                                                q.segment_length, dt));
    } else {
      L = 2;
      while (2 * L <= t.size() / 8) L *= 2;
    }
    sr.psd = welch_psd(vx, dt, {L, q.window});
    sr.acf = autocorrelation(vx, L);
    sr.tau_samples = integrated_time(vx);
    std::size_t peak = 1;
    for (std::size_t k = 1; k < sr.psd.psd.size(); ++k)
      if (sr.psd.psd[k] > sr.psd.psd[peak]) peak = k;
    sr.peak_frequency = sr.psd.psd.size() > 1 ? sr.psd.frequency[peak] : 0.0;
    // Segments of a few correlation times lose the slow part of the signal with their
    // means: the spectrum then holds a small share of the variance.
    if (double(L) < 10 * sr.tau_samples)
      a.warnings.push_back(fmt::format(
          "the spectrum's segments ({:g} time units) are shorter than 10 integrated correlation times of v_x "
          "({:.3g}): its integral is {:.0f}% of the variance of v_x; a longer run or --segment-length resolves "
          "the slow motion",
          double(L) * dt, sr.tau_samples * dt, 100 * sr.psd.integral / sr.psd.variance));
    a.spectrum = std::move(sr);
  }

  const bool no_scale = q.rule.scale == SegmentRule::Scale::MeanVelocity && !(s.V.mean > 0.0);
  if (q.segments && q.segments_optional && no_scale)
    a.warnings.push_back(fmt::format("stick-slip segments left out: the intruder is at rest (V = {:.6g}), "
                                     "so V is no threshold scale (--segments --scale median gives them)",
                                     s.V.mean));
  else if (q.segments)
    a.segments = segment(t, x, vx, s.V.mean, q.rule);
  return a;
}

void write_analysis_file(const RunAnalysis& a, AtomicFile& out) {
  {
    Provenance prov = current_provenance(omp_get_max_threads());
    prov.inputs.emplace_back(a.source, file_hash(a.source));
    h5::Handle f = h5::create_file(out.temp_path());
    h5::set_attr(f, "creator", std::string("granudrag ") + prov.version);
    h5::set_attr(f, "source", a.source);
    write_summary(f, a.summary, a.source);
    h5::Handle g = h5::create_group(f, "series");
    h5::write(g, "time", a.time.data(), {hsize_t(a.time.size())});
    h5::write(g, "x", a.x.data(), {hsize_t(a.x.size())});
    h5::write(g, "vx", a.vx.data(), {hsize_t(a.vx.size())});
    h5::set_attr(g, "what", std::string("the intruder's steady-state samples: time, unwrapped x, v_x"));
    h5::set_attr(g, "frame", a.frame);
    if (a.pdf) write_pdf(f, *a.pdf);
    if (a.spectrum) write_spectrum(f, *a.spectrum);
    if (a.segments) write_segments(f, *a.segments, a.rule);
    write_provenance(f, prov);
    h5::flush(f);
  }
  out.commit();
}

nlohmann::ordered_json analysis_json(const RunAnalysis& a) {
  nlohmann::ordered_json j = summary_json(a.summary);
  if (a.pdf) {
    const DisplacementStats& d = *a.pdf;
    nlohmann::ordered_json o;
    o["frame"] = a.frame;
    o["lag"] = d.lag;
    o["lag_samples"] = d.lag_samples;
    o["count"] = d.count;
    o["mean"] = d.mean.value;
    o["mean_err"] = d.mean.error;
    o["variance"] = d.variance.value;
    o["variance_err"] = d.variance.error;
    o["skewness"] = d.skewness.value;
    o["skewness_err"] = d.skewness.error;
    o["excess_kurtosis"] = d.excess_kurtosis.value;
    o["excess_kurtosis_err"] = d.excess_kurtosis.error;
    o["errors_converged"] = d.errors_converged;
    o["blocks"] = d.blocks;
    o["block_length"] = d.block_length;
    o["bins"] = d.pdf.density.size();
    o["bin_rule"] = d.pdf.rule;
    o["error_method"] = kJackknifeMethod;
    o["definitions"] = kMomentDefinitions;
    j["pdf"] = std::move(o);
  }
  if (a.spectrum) {
    const SpectrumResult& r = *a.spectrum;
    const Psd& p = r.psd;
    nlohmann::ordered_json o;
    o["signal"] = "v_x";
    o["frame"] = a.frame;
    o["window"] = window_name(p.window);
    o["segment_length"] = double(p.segment) * r.dt;
    o["segment_samples"] = p.segment;
    o["segments"] = p.segments;
    o["overlap"] = 0.5;
    o["df"] = p.df;
    o["f_nyquist"] = 0.5 / r.dt;
    o["variance"] = p.variance;
    o["psd_integral"] = p.integral;
    o["peak_frequency"] = r.peak_frequency;
    o["vx_integrated_autocorrelation_time"] = r.tau_samples * r.dt;
    o["normalisation"] = "one-sided; sum(psd) df = the segment-averaged variance of v_x (each segment's mean "
                         "removed), which estimates the variance when segments are much longer than tau_int";
    j["spectrum"] = std::move(o);
  }
  if (a.segments) {
    const Segmentation& s = *a.segments;
    nlohmann::ordered_json o;
    o["frame"] = a.frame;
    o["count"] = s.intervals.size();
    o["mean_duration"] = s.mean_duration;
    o["mean_displacement"] = s.mean_displacement;
    o["active_fraction"] = s.active_fraction;
    o["on"] = s.on;
    o["off"] = s.off;
    o["rule"] = a.rule.describe();
    j["segments"] = std::move(o);
  }
  return j;
}

std::string analysis_json_text(const RunAnalysis& a) {
  // Non-finite numbers print as null; text that is not UTF-8 (a file name) is replaced, not refused.
  return analysis_json(a).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string analysis_text(const RunAnalysis& a) {
  std::string o = to_text(a.summary);
  if (a.pdf) {
    const DisplacementStats& d = *a.pdf;
    o += fmt::format("P(dx) over lag {} ({} samples), {} displacements, {} bins ({}):\n", d.lag, d.lag_samples,
                     d.count, d.pdf.density.size(), d.pdf.rule);
    o += fmt::format("  mean {:.6g} +- {:.2g}, variance {:.6g} +- {:.2g}\n", d.mean.value, d.mean.error,
                     d.variance.value, d.variance.error);
    o += fmt::format("  skewness k3/k2^1.5 = {:.4g} +- {:.2g}, excess kurtosis k4/k2^2 - 3 = {:.4g} +- {:.2g}{}\n",
                     d.skewness.value, d.skewness.error, d.excess_kurtosis.value, d.excess_kurtosis.error,
                     d.errors_converged ? "" : "  (errors not converged: run longer)");
    o += fmt::format("  errors: block jackknife, {} blocks of {} samples (10 x tau_int = {:.1f})\n", d.blocks,
                     d.block_length, d.correlation_time);
  }
  if (a.spectrum) {
    const Psd& p = a.spectrum->psd;
    const double dt = a.spectrum->dt;
    o += fmt::format("PSD of v_x: Welch, {} window, {} segments of {:.6g} ({} samples), 50% overlap; df = {:.4g}\n",
                     window_name(p.window), p.segments, double(p.segment) * dt, p.segment, p.df);
    o += fmt::format("  integral {:.6g} vs variance {:.6g}; peak at f = {:.4g}; tau_int(v_x) = {:.4g}\n",
                     p.integral, p.variance, a.spectrum->peak_frequency, a.spectrum->tau_samples * dt);
  }
  if (a.segments) {
    const Segmentation& s = *a.segments;
    o += fmt::format("active intervals: {}, mean duration {:.4g}, mean displacement {:.4g}, active fraction "
                     "{:.3f}\n  rule: {}\n",
                     s.intervals.size(), s.mean_duration, s.mean_displacement, s.active_fraction, a.rule.describe());
  }
  return o;
}

}  // namespace gd
