#include "analysis/analysis_file.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "analysis/fields.hpp"
#include "analysis/frame.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"

namespace gd {

namespace {

// The datasets of each field group beside its attributes (fields.hpp).
void write_pdf(hid_t g, const DisplacementStats& d) {
  h5::write(g, "bin_edges", d.pdf.edges);
  h5::write(g, "density", d.pdf.density);
  h5::write(g, "gaussian", d.gaussian);
}

void write_spectrum(hid_t g, const SpectrumResult& r) {
  h5::write(g, "frequency", r.psd.frequency);
  h5::write(g, "psd", r.psd.psd);
}

void write_autocorrelation(hid_t g, const SpectrumResult& r) {
  std::vector<double> lag(r.acf.size());
  for (std::size_t k = 0; k < lag.size(); ++k) lag[k] = double(k) * r.dt;
  h5::write(g, "lag", lag);
  h5::write(g, "value", r.acf);
}

void write_segments(hid_t g, const Segmentation& s) {
  std::vector<double> start, end, disp, dur;
  for (const Interval& v : s.intervals)
    start.push_back(v.start), end.push_back(v.end), disp.push_back(v.displacement), dur.push_back(v.end - v.start);
  h5::write(g, "start", start);
  h5::write(g, "end", end);
  h5::write(g, "displacement", disp);
  h5::write(g, "duration", dur);
  for (auto [name, h] : {std::pair<const char*, const Histogram*>{"duration_histogram", &s.durations},
                         std::pair<const char*, const Histogram*>{"displacement_histogram", &s.displacements}}) {
    h5::Handle hg = h5::create_group(g, name);
    h5::write(hg, "bin_edges", h->edges);
    h5::write(hg, "density", h->density);
    h5::set_attr(hg, "bin_rule", h->rule);
  }
}

void write_datasets(hid_t g, std::string_view group, const RunAnalysis& a) {
  if (group == "pdf") write_pdf(g, *a.pdf);
  if (group == "spectrum") write_spectrum(g, *a.spectrum);
  if (group == "autocorrelation") write_autocorrelation(g, *a.spectrum);
  if (group == "segments") write_segments(g, *a.segments);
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
    // Each field group (fields.hpp) as a group of attributes, with its datasets.
    for (const FieldGroup& fg : analysis_fields()) {
      if (!fg.present(a)) continue;
      h5::Handle g = h5::create_group(f, std::string(fg.name));
      write_field_attrs(g, fg, a);
      write_datasets(g, fg.name, a);
    }
    h5::Handle g = h5::create_group(f, "series");
    h5::write(g, "time", a.time.data(), {hsize_t(a.time.size())});
    h5::write(g, "x", a.x.data(), {hsize_t(a.x.size())});
    h5::write(g, "vx", a.vx.data(), {hsize_t(a.vx.size())});
    h5::set_attr(g, "what", std::string("the intruder's steady-state samples: time, unwrapped x, v_x"));
    h5::set_attr(g, "frame", a.frame);
    write_provenance(f, prov);
    h5::flush(f);
  }
  out.commit();
}

nlohmann::ordered_json analysis_json(const RunAnalysis& a) {
  nlohmann::ordered_json j;
  for (const FieldGroup& g : analysis_fields()) {
    if (!g.present(a)) continue;
    if (g.name == "summary") {
      put_fields(j, g, a);
      continue;
    }
    nlohmann::ordered_json o;
    put_fields(o, g, a);
    j[std::string(g.name)] = std::move(o);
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
