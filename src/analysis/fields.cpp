#include "analysis/fields.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include <array>
#include <type_traits>

#include "analysis/analysis_file.hpp"
#include "io/h5.hpp"

namespace gd {

namespace {

using A = const RunAnalysis&;

// Units in the code's units (grain diameter d, grain mass m, spring constant k).
constexpr std::string_view kVelocity = "d sqrt(k/m)", kForce = "k d", kTime = "sqrt(m/k)", kLength = "d",
                           kOne = "1", kNone = "", kRate = "sqrt(k/m)";
// The frame of P(dx), the spectrum and the segments is the analysis's (`frame`).
constexpr std::string_view kAsFrame = "as frame", kPacking = "packing", kLab = "lab";

const RunSummary& S(A a) { return a.summary; }
std::int64_t I(std::size_t v) { return std::int64_t(v); }

constexpr std::string_view kMethod =
    "steady state by MSER-5 on the interval velocities; errors by block averaging (Flyvbjerg-Petersen plateau)";
constexpr std::string_view kFrameDefinition =
    "V and V_err: the intruder relative to the grains' centre of mass; V_lab and V_lab_err: the lab frame, same "
    "window; V_run, V_lab_run: the two frames over the whole run from t = 0";
constexpr std::string_view kModels =
    "at V: collision model (1 + e) m_r (D + 1)^2 phi V^2 and linear law zeta / (1 - e) m_r (D + 1)^2 phi V with e "
    "of a grain pair (the paper's); *_intruder_e with e of the intruder-grain pair";

// A field whose type is what its getter returns (bool, int64, double or string).
template <class R>
constexpr FieldType type_of() {
  if constexpr (std::is_same_v<R, bool>)
    return FieldType::Bool;
  else if constexpr (std::is_same_v<R, std::int64_t>)
    return FieldType::Int;
  else if constexpr (std::is_same_v<R, double>)
    return FieldType::Number;
  else {
    static_assert(std::is_same_v<R, std::string>, "a field is a bool, an int64, a double or a string");
    return FieldType::Text;
  }
}
template <class Get>
Field field(std::string_view name, std::string_view unit, std::string_view frame, std::string_view description,
            Get) {
  using R = std::decay_t<std::invoke_result_t<Get, A>>;
  return {name, type_of<R>(), unit, frame, description, [](A a) -> FieldValue { return Get{}(a); }};
}

const std::array kSummary = {
    field("source", kNone, kNone, "the run file analysed", [](A a) { return a.source; }),
    field("phi", kOne, kNone, "the packing fraction (system.phi)",
          [](A a) { return S(a).status.phi; }),
    field("D", kLength, kNone, "the intruder's diameter",
          [](A a) { return S(a).status.diameter; }),
    field("N", kNone, kNone, "grains", [](A a) { return std::int64_t(S(a).status.n); }),
    field("F_ex", kForce, kNone, "the pulling force on the intruder (drive.force)",
          [](A a) { return S(a).status.force; }),
    field("V", kVelocity, kPacking, "the intruder's mean velocity along x over the steady window",
          [](A a) { return S(a).V.mean; }),
    field("V_err", kVelocity, kPacking, "V's error (block averaging)",
          [](A a) { return S(a).V.error; }),
    field("V_err_converged", kNone, kNone, "whether V_err reached its blocking plateau",
          [](A a) { return S(a).V.converged; }),
    field("V_lab", kVelocity, kLab, "V in the lab frame, same window",
          [](A a) { return S(a).V_lab.mean; }),
    field("V_lab_err", kVelocity, kLab, "V_lab's error", [](A a) { return S(a).V_lab.error; }),
    field("V_run", kVelocity, kPacking, "V over the whole run from t = 0 (start-up included)",
          [](A a) { return S(a).V_run.mean; }),
    field("V_run_err", kVelocity, kPacking, "V_run's error", [](A a) { return S(a).V_run.error; }),
    field("V_lab_run", kVelocity, kLab, "V_lab over the whole run from t = 0",
          [](A a) { return S(a).V_lab_run.mean; }),
    field("V_lab_run_err", kVelocity, kLab, "V_lab_run's error",
          [](A a) { return S(a).V_lab_run.error; }),
    field("frame", kNone, kNone, "the frame of V (packing: relative to the grains' centre of mass)",
          [](A) { return std::string(kPacking); }),
    field("frame_definition", kNone, kNone, "what each frame's V is",
          [](A) { return std::string(kFrameDefinition); }),
    field("com_source", kNone, kNone, "how the grains' centre of mass was found (recorded or reconstructed)",
          [](A a) { return S(a).com_source; }),
    field("F_c", kForce, kNone, "the mean contact force on the intruder along x, steady window",
          [](A a) { return S(a).Fc.mean; }),
    field("F_c_err", kForce, kNone, "F_c's error", [](A a) { return S(a).Fc.error; }),
    field("steps", kNone, kNone, "time steps done",
          [](A a) { return std::int64_t(S(a).status.steps_done); }),
    field("steps_total", kNone, kNone, "time steps the run asks for",
          [](A a) { return std::int64_t(S(a).status.steps_total); }),
    field("complete", kNone, kNone, "whether the run reached its last step",
          [](A a) { return S(a).status.complete; }),
    field("threads", kNone, kNone, "OpenMP threads of the run",
          [](A a) { return std::int64_t(S(a).status.threads); }),
    field("wall_seconds", "s", kNone, "wall-clock time of the time loop (not set-up or packing)",
          [](A a) { return S(a).status.wall_seconds; }),
    field("steps_per_second", "1/s", kNone, "steps / wall_seconds (the time loop only)",
          [](A a) {
            const RunStatus& t = S(a).status;
            return t.wall_seconds > 0 ? double(t.steps_done) / t.wall_seconds : 0.0;
          }),
    field("state_hash", kNone, kNone, "the hash of the final state (bit-for-bit identity)",
          [](A a) { return S(a).status.state_hash; }),
    field("samples", kNone, kNone, "samples in the record", [](A a) { return std::int64_t(S(a).samples); }),
    field("record_ok", kNone, kNone, "whether the samples are steps 0, s, 2s, ... each exactly once",
          [](A a) { return S(a).record_ok; }),
    field("steady_from_step", kNone, kNone, "the first step of the steady window",
          [](A a) { return std::int64_t(S(a).steady_from_step); }),
    field("steady_from_time", kTime, kNone, "the time the steady window starts",
          [](A a) { return S(a).steady_from_time; }),
    field("steady_from_travel", kLength, kPacking, "the intruder's travel before the steady window",
          [](A a) { return S(a).steady_from_travel; }),
    field("steady_samples", kNone, kNone, "interval velocities in the steady window",
          [](A a) { return std::int64_t(S(a).steady_samples); }),
    field("k", "k", kNone, "the contact spring constant", [](A a) { return S(a).k; }),
    field("zeta", "sqrt(m k)", kNone, "the contact dashpot coefficient", [](A a) { return S(a).zeta; }),
    field("restitution", kOne, kNone, "the grain pair's normal restitution e",
          [](A a) { return S(a).models.restitution; }),
    field("collision_model_F", kForce, kNone, "the collision model's drag at V (grain-pair e)",
          [](A a) { return S(a).models.collision; }),
    field("linear_law_F", kForce, kNone, "the linear law's drag at V (grain-pair e)",
          [](A a) { return S(a).models.linear; }),
    field("restitution_intruder", kOne, kNone, "the intruder-grain pair's normal restitution",
          [](A a) { return S(a).models.restitution_intruder; }),
    field("collision_model_F_intruder_e", kForce, kNone, "the collision model at V, intruder-grain e",
          [](A a) { return S(a).models.collision_intruder; }),
    field("linear_law_F_intruder_e", kForce, kNone, "the linear law at V, intruder-grain e",
          [](A a) { return S(a).models.linear_intruder; }),
    field("models", kNone, kNone, "the models' formulas", [](A) { return std::string(kModels); }),
    field("method", kNone, kNone, "how V and the errors are found",
          [](A) { return std::string(kMethod); }),
};

const DisplacementStats& P(A a) { return *a.pdf; }
const std::array kPdf = {
    field("frame", kNone, kNone, "the frame of the displacements", [](A a) { return a.frame; }),
    field("lag", kTime, kNone, "the lag of the displacements dx", [](A a) { return P(a).lag; }),
    field("lag_samples", kNone, kNone, "the lag in samples", [](A a) { return I(P(a).lag_samples); }),
    field("count", kNone, kNone, "displacements used", [](A a) { return I(P(a).count); }),
    field("mean", kLength, kAsFrame, "mean of dx", [](A a) { return P(a).mean.value; }),
    field("mean_err", kLength, kAsFrame, "its error", [](A a) { return P(a).mean.error; }),
    field("variance", "d^2", kAsFrame, "variance k2 of dx", [](A a) { return P(a).variance.value; }),
    field("variance_err", "d^2", kAsFrame, "its error", [](A a) { return P(a).variance.error; }),
    field("skewness", kOne, kAsFrame, "k3 / k2^(3/2)", [](A a) { return P(a).skewness.value; }),
    field("skewness_err", kOne, kAsFrame, "its error", [](A a) { return P(a).skewness.error; }),
    field("excess_kurtosis", kOne, kAsFrame, "k4 / k2^2 - 3",
          [](A a) { return P(a).excess_kurtosis.value; }),
    field("excess_kurtosis_err", kOne, kAsFrame, "its error",
          [](A a) { return P(a).excess_kurtosis.error; }),
    field("errors_converged", kNone, kNone, "whether the jackknife blocks outlast the correlation time",
          [](A a) { return P(a).errors_converged; }),
    field("blocks", kNone, kNone, "jackknife blocks", [](A a) { return I(P(a).blocks); }),
    field("block_length", kNone, kNone, "samples per block", [](A a) { return I(P(a).block_length); }),
    field("correlation_time_samples", kNone, kNone, "the correlation time of dx, in samples",
          [](A a) { return P(a).correlation_time; }),
    field("bins", kNone, kNone, "histogram bins", [](A a) { return I(P(a).pdf.density.size()); }),
    field("bin_rule", kNone, kNone, "how the bins were chosen", [](A a) { return P(a).pdf.rule; }),
    field("error_method", kNone, kNone, "how the errors are found",
          [](A) { return std::string(kJackknifeMethod); }),
    field("definitions", kNone, kNone, "the moments' definitions",
          [](A) { return std::string(kMomentDefinitions); }),
    field("density_normalisation", kNone, kNone, "what density and gaussian are",
          [](A) {
            return std::string("count / (n bin width): integrates to 1; gaussian = bin average of the normal with "
                               "the same mean and variance");
          }),
};

const SpectrumResult& Q(A a) { return *a.spectrum; }
const std::array kSpectrum = {
    field("signal", kNone, kNone, "the signal", [](A) { return std::string("v_x"); }),
    field("frame", kNone, kNone, "the frame of v_x", [](A a) { return a.frame; }),
    field("window", kNone, kNone, "Welch's window", [](A a) { return std::string(window_name(Q(a).psd.window)); }),
    field("segment_length", kTime, kNone, "Welch's segment length",
          [](A a) { return double(Q(a).psd.segment) * Q(a).dt; }),
    field("segment_samples", kNone, kNone, "samples per segment", [](A a) { return I(Q(a).psd.segment); }),
    field("segments", kNone, kNone, "segments averaged", [](A a) { return I(Q(a).psd.segments); }),
    field("overlap", kOne, kNone, "the segments' overlap", [](A) { return 0.5; }),
    field("df", kRate, kNone, "the frequency resolution", [](A a) { return Q(a).psd.df; }),
    field("f_nyquist", kRate, kNone, "the Nyquist frequency", [](A a) { return 0.5 / Q(a).dt; }),
    field("variance", "d^2 k/m", kAsFrame, "the variance of v_x", [](A a) { return Q(a).psd.variance; }),
    field("psd_integral", "d^2 k/m", kAsFrame, "sum(psd) df", [](A a) { return Q(a).psd.integral; }),
    field("peak_frequency", kRate, kNone, "the frequency of the largest psd above 0",
          [](A a) { return Q(a).peak_frequency; }),
    field("vx_integrated_autocorrelation_time", kTime, kNone, "tau_int of v_x",
          [](A a) { return Q(a).tau_samples * Q(a).dt; }),
    field("normalisation", kNone, kNone, "what psd integrates to",
          [](A) {
            return std::string("one-sided; sum(psd) df = the segment-averaged variance of v_x (each segment's mean "
                               "removed), which estimates the variance when segments are much longer than tau_int");
          }),
};

const std::array kAutocorrelation = {
    field("integrated_time", kTime, kNone, "tau_int of v_x", [](A a) { return Q(a).tau_samples * Q(a).dt; }),
    field("integrated_time_samples", kNone, kNone, "tau_int in samples",
          [](A a) { return Q(a).tau_samples; }),
    field("definition", kNone, kNone, "the autocorrelation's definition",
          [](A) {
            return std::string("rho(k) = C(k)/C(0), C(k) the mean of the n-k products (v_i - <v>)(v_{i+k} - <v>); "
                               "by FFT, zero-padded");
          }),
};

const Segmentation& G(A a) { return *a.segments; }
const std::array kSegments = {
    field("frame", kNone, kNone, "the frame of v_x", [](A a) { return a.frame; }),
    field("count", kNone, kNone, "active intervals", [](A a) { return I(G(a).intervals.size()); }),
    field("mean_duration", kTime, kNone, "their mean duration", [](A a) { return G(a).mean_duration; }),
    field("mean_displacement", kLength, kAsFrame, "their mean displacement",
          [](A a) { return G(a).mean_displacement; }),
    field("active_fraction", kOne, kNone, "the fraction of time in them",
          [](A a) { return G(a).active_fraction; }),
    field("on", kVelocity, kAsFrame, "the threshold that starts an interval", [](A a) { return G(a).on; }),
    field("off", kVelocity, kAsFrame, "the threshold that ends it", [](A a) { return G(a).off; }),
    field("rule", kNone, kNone, "the rule in one line", [](A a) { return a.rule.describe(); }),
    field("scale", kNone, kNone, "the thresholds' scale (V or the median speed)",
          [](A a) { return std::string(scale_name(a.rule.scale)); }),
    field("scale_value", kVelocity, kAsFrame, "its value", [](A a) { return G(a).scale; }),
    field("on_factor", kOne, kNone, "on / scale", [](A a) { return a.rule.on_factor; }),
    field("off_factor", kOne, kNone, "off / scale", [](A a) { return a.rule.off_factor; }),
    field("smooth", kTime, kNone, "the smoothing window of v_x", [](A a) { return a.rule.smooth; }),
    field("smooth_samples", kNone, kNone, "the window in samples", [](A a) { return I(G(a).window); }),
    field("min_duration", kTime, kNone, "the shortest interval kept", [](A a) { return a.rule.min_duration; }),
    field("min_gap", kTime, kNone, "the shortest gap kept between intervals",
          [](A a) { return a.rule.min_gap; }),
};

const std::array kGroups = {
    FieldGroup{"summary", kSummary, [](A) { return true; }},
    FieldGroup{"pdf", kPdf, [](A a) { return a.pdf.has_value(); }},
    FieldGroup{"spectrum", kSpectrum, [](A a) { return a.spectrum.has_value(); }},
    FieldGroup{"autocorrelation", kAutocorrelation, [](A a) { return a.spectrum.has_value(); }},
    FieldGroup{"segments", kSegments, [](A a) { return a.segments.has_value(); }},
};

}  // namespace

const char* type_name(FieldType t) {
  switch (t) {
    case FieldType::Bool: return "bool";
    case FieldType::Int: return "int";
    case FieldType::Number: return "number";
    case FieldType::Text: return "text";
  }
  return "?";
}

std::span<const FieldGroup> analysis_fields() { return kGroups; }

void write_field_attrs(hid_t loc, const FieldGroup& g, const RunAnalysis& a) {
  for (const Field& f : g.fields) {
    const std::string name(f.name);
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, bool>)
            h5::set_attr(loc, name, std::int64_t(v));
          else
            h5::set_attr(loc, name, v);
        },
        f.get(a));
  }
}

void put_fields(nlohmann::ordered_json& j, const FieldGroup& g, const RunAnalysis& a) {
  for (const Field& f : g.fields) std::visit([&](const auto& v) { j[std::string(f.name)] = v; }, f.get(a));
}

std::string fields_text() {
  std::string o;
  for (const FieldGroup& g : kGroups) {
    o += fmt::format("{} (HDF5 /{}; JSON {}):\n", g.name, g.name,
                     g.name == "summary" ? std::string("top level") : fmt::format("\"{}\"", g.name));
    for (const Field& f : g.fields)
      o += fmt::format("  {:<36} {:<7} {:<12} {:<9} {}\n", f.name, type_name(f.type), f.unit.empty() ? "-" : f.unit,
                       f.frame.empty() ? "-" : f.frame, f.description);
  }
  return o;
}

std::string fields_json_text() {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const FieldGroup& g : kGroups)
    for (const Field& f : g.fields)
      all.push_back({{"group", g.name}, {"name", f.name}, {"type", type_name(f.type)}, {"unit", f.unit},
                     {"frame", f.frame}, {"description", f.description}});
  return all.dump(2) + "\n";
}

}  // namespace gd
