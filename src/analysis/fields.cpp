#include "fields.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include <array>

#include "analysis_file.hpp"
#include "h5.hpp"

namespace gd {

namespace {

using T = FieldType;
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

const std::array kSummary = {
    Field{"source", T::Text, kNone, kNone, "the run file analysed", [](A a) -> FieldValue { return a.source; }},
    Field{"phi", T::Number, kOne, kNone, "the packing fraction (system.phi)",
          [](A a) -> FieldValue { return S(a).status.phi; }},
    Field{"D", T::Number, kLength, kNone, "the intruder's diameter",
          [](A a) -> FieldValue { return S(a).status.diameter; }},
    Field{"N", T::Int, kNone, kNone, "grains", [](A a) -> FieldValue { return std::int64_t(S(a).status.n); }},
    Field{"F_ex", T::Number, kForce, kNone, "the pulling force on the intruder (drive.force)",
          [](A a) -> FieldValue { return S(a).status.force; }},
    Field{"V", T::Number, kVelocity, kPacking, "the intruder's mean velocity along x over the steady window",
          [](A a) -> FieldValue { return S(a).V.mean; }},
    Field{"V_err", T::Number, kVelocity, kPacking, "V's error (block averaging)",
          [](A a) -> FieldValue { return S(a).V.error; }},
    Field{"V_err_converged", T::Bool, kNone, kNone, "whether V_err reached its blocking plateau",
          [](A a) -> FieldValue { return S(a).V.converged; }},
    Field{"V_lab", T::Number, kVelocity, kLab, "V in the lab frame, same window",
          [](A a) -> FieldValue { return S(a).V_lab.mean; }},
    Field{"V_lab_err", T::Number, kVelocity, kLab, "V_lab's error", [](A a) -> FieldValue { return S(a).V_lab.error; }},
    Field{"V_run", T::Number, kVelocity, kPacking, "V over the whole run from t = 0 (start-up included)",
          [](A a) -> FieldValue { return S(a).V_run.mean; }},
    Field{"V_run_err", T::Number, kVelocity, kPacking, "V_run's error", [](A a) -> FieldValue { return S(a).V_run.error; }},
    Field{"V_lab_run", T::Number, kVelocity, kLab, "V_lab over the whole run from t = 0",
          [](A a) -> FieldValue { return S(a).V_lab_run.mean; }},
    Field{"V_lab_run_err", T::Number, kVelocity, kLab, "V_lab_run's error",
          [](A a) -> FieldValue { return S(a).V_lab_run.error; }},
    Field{"frame", T::Text, kNone, kNone, "the frame of V (packing: relative to the grains' centre of mass)",
          [](A) -> FieldValue { return std::string(kPacking); }},
    Field{"frame_definition", T::Text, kNone, kNone, "what each frame's V is",
          [](A) -> FieldValue { return std::string(kFrameDefinition); }},
    Field{"com_source", T::Text, kNone, kNone, "how the grains' centre of mass was found (recorded or reconstructed)",
          [](A a) -> FieldValue { return S(a).com_source; }},
    Field{"F_c", T::Number, kForce, kNone, "the mean contact force on the intruder along x, steady window",
          [](A a) -> FieldValue { return S(a).Fc.mean; }},
    Field{"F_c_err", T::Number, kForce, kNone, "F_c's error", [](A a) -> FieldValue { return S(a).Fc.error; }},
    Field{"steps", T::Int, kNone, kNone, "time steps done",
          [](A a) -> FieldValue { return std::int64_t(S(a).status.steps_done); }},
    Field{"steps_total", T::Int, kNone, kNone, "time steps the run asks for",
          [](A a) -> FieldValue { return std::int64_t(S(a).status.steps_total); }},
    Field{"complete", T::Bool, kNone, kNone, "whether the run reached its last step",
          [](A a) -> FieldValue { return S(a).status.complete; }},
    Field{"threads", T::Int, kNone, kNone, "OpenMP threads of the run",
          [](A a) -> FieldValue { return std::int64_t(S(a).status.threads); }},
    Field{"wall_seconds", T::Number, "s", kNone, "wall-clock time of the time loop (not set-up or packing)",
          [](A a) -> FieldValue { return S(a).status.wall_seconds; }},
    Field{"steps_per_second", T::Number, "1/s", kNone, "steps / wall_seconds (the time loop only)",
          [](A a) -> FieldValue {
            const RunStatus& t = S(a).status;
            return t.wall_seconds > 0 ? double(t.steps_done) / t.wall_seconds : 0.0;
          }},
    Field{"state_hash", T::Text, kNone, kNone, "the hash of the final state (bit-for-bit identity)",
          [](A a) -> FieldValue { return S(a).status.state_hash; }},
    Field{"samples", T::Int, kNone, kNone, "samples in the record", [](A a) -> FieldValue { return std::int64_t(S(a).samples); }},
    Field{"record_ok", T::Bool, kNone, kNone, "whether the samples are steps 0, s, 2s, ... each exactly once",
          [](A a) -> FieldValue { return S(a).record_ok; }},
    Field{"steady_from_step", T::Int, kNone, kNone, "the first step of the steady window",
          [](A a) -> FieldValue { return std::int64_t(S(a).steady_from_step); }},
    Field{"steady_from_time", T::Number, kTime, kNone, "the time the steady window starts",
          [](A a) -> FieldValue { return S(a).steady_from_time; }},
    Field{"steady_from_travel", T::Number, kLength, kPacking, "the intruder's travel before the steady window",
          [](A a) -> FieldValue { return S(a).steady_from_travel; }},
    Field{"steady_samples", T::Int, kNone, kNone, "interval velocities in the steady window",
          [](A a) -> FieldValue { return std::int64_t(S(a).steady_samples); }},
    Field{"k", T::Number, "k", kNone, "the contact spring constant", [](A a) -> FieldValue { return S(a).k; }},
    Field{"zeta", T::Number, "sqrt(m k)", kNone, "the contact dashpot coefficient", [](A a) -> FieldValue { return S(a).zeta; }},
    Field{"restitution", T::Number, kOne, kNone, "the grain pair's normal restitution e",
          [](A a) -> FieldValue { return S(a).models.restitution; }},
    Field{"collision_model_F", T::Number, kForce, kNone, "the collision model's drag at V (grain-pair e)",
          [](A a) -> FieldValue { return S(a).models.collision; }},
    Field{"linear_law_F", T::Number, kForce, kNone, "the linear law's drag at V (grain-pair e)",
          [](A a) -> FieldValue { return S(a).models.linear; }},
    Field{"restitution_intruder", T::Number, kOne, kNone, "the intruder-grain pair's normal restitution",
          [](A a) -> FieldValue { return S(a).models.restitution_intruder; }},
    Field{"collision_model_F_intruder_e", T::Number, kForce, kNone, "the collision model at V, intruder-grain e",
          [](A a) -> FieldValue { return S(a).models.collision_intruder; }},
    Field{"linear_law_F_intruder_e", T::Number, kForce, kNone, "the linear law at V, intruder-grain e",
          [](A a) -> FieldValue { return S(a).models.linear_intruder; }},
    Field{"models", T::Text, kNone, kNone, "the models' formulas", [](A) -> FieldValue { return std::string(kModels); }},
    Field{"method", T::Text, kNone, kNone, "how V and the errors are found",
          [](A) -> FieldValue { return std::string(kMethod); }},
};

const DisplacementStats& P(A a) { return *a.pdf; }
const std::array kPdf = {
    Field{"frame", T::Text, kNone, kNone, "the frame of the displacements", [](A a) -> FieldValue { return a.frame; }},
    Field{"lag", T::Number, kTime, kNone, "the lag of the displacements dx", [](A a) -> FieldValue { return P(a).lag; }},
    Field{"lag_samples", T::Int, kNone, kNone, "the lag in samples", [](A a) -> FieldValue { return I(P(a).lag_samples); }},
    Field{"count", T::Int, kNone, kNone, "displacements used", [](A a) -> FieldValue { return I(P(a).count); }},
    Field{"mean", T::Number, kLength, kAsFrame, "mean of dx", [](A a) -> FieldValue { return P(a).mean.value; }},
    Field{"mean_err", T::Number, kLength, kAsFrame, "its error", [](A a) -> FieldValue { return P(a).mean.error; }},
    Field{"variance", T::Number, "d^2", kAsFrame, "variance k2 of dx", [](A a) -> FieldValue { return P(a).variance.value; }},
    Field{"variance_err", T::Number, "d^2", kAsFrame, "its error", [](A a) -> FieldValue { return P(a).variance.error; }},
    Field{"skewness", T::Number, kOne, kAsFrame, "k3 / k2^(3/2)", [](A a) -> FieldValue { return P(a).skewness.value; }},
    Field{"skewness_err", T::Number, kOne, kAsFrame, "its error", [](A a) -> FieldValue { return P(a).skewness.error; }},
    Field{"excess_kurtosis", T::Number, kOne, kAsFrame, "k4 / k2^2 - 3",
          [](A a) -> FieldValue { return P(a).excess_kurtosis.value; }},
    Field{"excess_kurtosis_err", T::Number, kOne, kAsFrame, "its error",
          [](A a) -> FieldValue { return P(a).excess_kurtosis.error; }},
    Field{"errors_converged", T::Bool, kNone, kNone, "whether the jackknife blocks outlast the correlation time",
          [](A a) -> FieldValue { return P(a).errors_converged; }},
    Field{"blocks", T::Int, kNone, kNone, "jackknife blocks", [](A a) -> FieldValue { return I(P(a).blocks); }},
    Field{"block_length", T::Int, kNone, kNone, "samples per block", [](A a) -> FieldValue { return I(P(a).block_length); }},
    Field{"correlation_time_samples", T::Number, kNone, kNone, "the correlation time of dx, in samples",
          [](A a) -> FieldValue { return P(a).correlation_time; }},
    Field{"bins", T::Int, kNone, kNone, "histogram bins", [](A a) -> FieldValue { return I(P(a).pdf.density.size()); }},
    Field{"bin_rule", T::Text, kNone, kNone, "how the bins were chosen", [](A a) -> FieldValue { return P(a).pdf.rule; }},
    Field{"error_method", T::Text, kNone, kNone, "how the errors are found",
          [](A) -> FieldValue { return std::string(kJackknifeMethod); }},
    Field{"definitions", T::Text, kNone, kNone, "the moments' definitions",
          [](A) -> FieldValue { return std::string(kMomentDefinitions); }},
    Field{"density_normalisation", T::Text, kNone, kNone, "what density and gaussian are",
          [](A) -> FieldValue {
            return std::string("count / (n bin width): integrates to 1; gaussian = bin average of the normal with "
                               "the same mean and variance");
          }},
};

const SpectrumResult& Q(A a) { return *a.spectrum; }
const std::array kSpectrum = {
    Field{"signal", T::Text, kNone, kNone, "the signal", [](A) -> FieldValue { return std::string("v_x"); }},
    Field{"frame", T::Text, kNone, kNone, "the frame of v_x", [](A a) -> FieldValue { return a.frame; }},
    Field{"window", T::Text, kNone, kNone, "Welch's window", [](A a) -> FieldValue { return std::string(window_name(Q(a).psd.window)); }},
    Field{"segment_length", T::Number, kTime, kNone, "Welch's segment length",
          [](A a) -> FieldValue { return double(Q(a).psd.segment) * Q(a).dt; }},
    Field{"segment_samples", T::Int, kNone, kNone, "samples per segment", [](A a) -> FieldValue { return I(Q(a).psd.segment); }},
    Field{"segments", T::Int, kNone, kNone, "segments averaged", [](A a) -> FieldValue { return I(Q(a).psd.segments); }},
    Field{"overlap", T::Number, kOne, kNone, "the segments' overlap", [](A) -> FieldValue { return 0.5; }},
    Field{"df", T::Number, kRate, kNone, "the frequency resolution", [](A a) -> FieldValue { return Q(a).psd.df; }},
    Field{"f_nyquist", T::Number, kRate, kNone, "the Nyquist frequency", [](A a) -> FieldValue { return 0.5 / Q(a).dt; }},
    Field{"variance", T::Number, "d^2 k/m", kAsFrame, "the variance of v_x", [](A a) -> FieldValue { return Q(a).psd.variance; }},
    Field{"psd_integral", T::Number, "d^2 k/m", kAsFrame, "sum(psd) df", [](A a) -> FieldValue { return Q(a).psd.integral; }},
    Field{"peak_frequency", T::Number, kRate, kNone, "the frequency of the largest psd above 0",
          [](A a) -> FieldValue { return Q(a).peak_frequency; }},
    Field{"vx_integrated_autocorrelation_time", T::Number, kTime, kNone, "tau_int of v_x",
          [](A a) -> FieldValue { return Q(a).tau_samples * Q(a).dt; }},
    Field{"normalisation", T::Text, kNone, kNone, "what psd integrates to",
          [](A) -> FieldValue {
            return std::string("one-sided; sum(psd) df = the segment-averaged variance of v_x (each segment's mean "
                               "removed), which estimates the variance when segments are much longer than tau_int");
          }},
};

const std::array kAutocorrelation = {
    Field{"integrated_time", T::Number, kTime, kNone, "tau_int of v_x", [](A a) -> FieldValue { return Q(a).tau_samples * Q(a).dt; }},
    Field{"integrated_time_samples", T::Number, kNone, kNone, "tau_int in samples",
          [](A a) -> FieldValue { return Q(a).tau_samples; }},
    Field{"definition", T::Text, kNone, kNone, "the autocorrelation's definition",
          [](A) -> FieldValue {
            return std::string("rho(k) = C(k)/C(0), C(k) the mean of the n-k products (v_i - <v>)(v_{i+k} - <v>); "
                               "by FFT, zero-padded");
          }},
};

const Segmentation& G(A a) { return *a.segments; }
const std::array kSegments = {
    Field{"frame", T::Text, kNone, kNone, "the frame of v_x", [](A a) -> FieldValue { return a.frame; }},
    Field{"count", T::Int, kNone, kNone, "active intervals", [](A a) -> FieldValue { return I(G(a).intervals.size()); }},
    Field{"mean_duration", T::Number, kTime, kNone, "their mean duration", [](A a) -> FieldValue { return G(a).mean_duration; }},
    Field{"mean_displacement", T::Number, kLength, kAsFrame, "their mean displacement",
          [](A a) -> FieldValue { return G(a).mean_displacement; }},
    Field{"active_fraction", T::Number, kOne, kNone, "the fraction of time in them",
          [](A a) -> FieldValue { return G(a).active_fraction; }},
    Field{"on", T::Number, kVelocity, kAsFrame, "the threshold that starts an interval", [](A a) -> FieldValue { return G(a).on; }},
    Field{"off", T::Number, kVelocity, kAsFrame, "the threshold that ends it", [](A a) -> FieldValue { return G(a).off; }},
    Field{"rule", T::Text, kNone, kNone, "the rule in one line", [](A a) -> FieldValue { return a.rule.describe(); }},
    Field{"scale", T::Text, kNone, kNone, "the thresholds' scale (V or the median speed)",
          [](A a) -> FieldValue { return std::string(scale_name(a.rule.scale)); }},
    Field{"scale_value", T::Number, kVelocity, kAsFrame, "its value", [](A a) -> FieldValue { return G(a).scale; }},
    Field{"on_factor", T::Number, kOne, kNone, "on / scale", [](A a) -> FieldValue { return a.rule.on_factor; }},
    Field{"off_factor", T::Number, kOne, kNone, "off / scale", [](A a) -> FieldValue { return a.rule.off_factor; }},
    Field{"smooth", T::Number, kTime, kNone, "the smoothing window of v_x", [](A a) -> FieldValue { return a.rule.smooth; }},
    Field{"smooth_samples", T::Int, kNone, kNone, "the window in samples", [](A a) -> FieldValue { return I(G(a).window); }},
    Field{"min_duration", T::Number, kTime, kNone, "the shortest interval kept", [](A a) -> FieldValue { return a.rule.min_duration; }},
    Field{"min_gap", T::Number, kTime, kNone, "the shortest gap kept between intervals",
          [](A a) -> FieldValue { return a.rule.min_gap; }},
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
