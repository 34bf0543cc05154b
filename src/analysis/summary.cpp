#include "analysis/summary.hpp"

#include <fmt/core.h>

#include <cmath>
#include <vector>

#include "sim/models.hpp"
#include "analysis/steady_state.hpp"

namespace gd {

namespace {
// Interval velocities of a track.
std::vector<double> interval_velocities(const std::vector<double>& x, const std::vector<double>& t) {
  std::vector<double> u(x.size() - 1);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) u[i] = (x[i + 1] - x[i]) / (t[i + 1] - t[i]);
  return u;
}
}  // namespace

RunSummary summarize(const RunRecord& r, const Frames& f, long sample_every, double k, double zeta) {
  RunSummary s;
  s.status = r.status;
  s.k = k;
  s.zeta = zeta;
  s.samples = long(r.step.size());
  s.record_ok = true;
  for (std::size_t i = 0; i < r.step.size(); ++i)
    s.record_ok = s.record_ok && r.step[i] == long(i) * sample_every;
  const std::size_t n = r.step.size();
  if (n < 3) return s;
  s.com_source = f.com_source;
  const std::vector<double> u = interval_velocities(f.packing.x, r.time);
  const std::vector<double> u_lab = interval_velocities(f.lab.x, r.time);
  const std::size_t start = steady_state_start(u);
  s.steady_from_step = r.step[start];
  s.steady_from_time = r.time[start];
  s.steady_from_travel = f.packing.x[start] - f.packing.x[0];
  s.steady_samples = long(u.size() - start);
  s.V = block_average(std::span<const double>(u).subspan(start));
  s.V_lab = block_average(std::span<const double>(u_lab).subspan(start));
  s.V_run = block_average(u);
  s.V_lab_run = block_average(u_lab);
  s.Fc = block_average(std::span<const double>(r.fc).subspan(start + 1));
  s.models = drag_models(ContactLaw{k, zeta}, r.status.diameter, r.status.phi, s.V.mean);
  return s;
}

std::string to_text(const RunSummary& s) {
  const RunStatus& t = s.status;
  std::string o;
  o += fmt::format("run: phi = {}, D = {}, N = {}, F_ex = {}; {} of {} steps{}\n", t.phi, t.diameter,
                   t.n, t.force, t.steps_done, t.steps_total, t.complete ? "" : " (incomplete)");
  o += fmt::format("steady state from t = {:.1f} (step {}, after {:.1f} grain diameters of travel), {} "
                   "samples (MSER-5)\n", s.steady_from_time, s.steady_from_step, s.steady_from_travel,
                   s.steady_samples);
  o += fmt::format("V     = {:.6g} +- {:.2g}{}  (packing's frame: relative to the grains' centre of "
                   "mass, {})\n", s.V.mean, s.V.error,
                   s.V.converged ? "" : "  (error not converged: run longer)", s.com_source);
  o += fmt::format("V_lab = {:.6g} +- {:.2g}  (lab frame)\n", s.V_lab.mean, s.V_lab.error);
  o += fmt::format("over the whole run from t = 0: V {:.6g} +- {:.2g}, V_lab {:.6g} +- {:.2g}\n", s.V_run.mean,
                   s.V_run.error, s.V_lab_run.mean, s.V_lab_run.error);
  o += fmt::format("<F_c> = {:.6g} +- {:.2g}\n", s.Fc.mean, s.Fc.error);
  const DragModels& m = s.models;
  o += fmt::format("drag F_ex = {}; at this V collision model {:.4g}, linear law {:.4g} (grain-pair e = "
                   "{:.3f}); {:.4g}, {:.4g} with the intruder-grain e = {:.3f}\n",
                   t.force, m.collision, m.linear, m.restitution, m.collision_intruder,
                   m.linear_intruder, m.restitution_intruder);
  o += fmt::format("time loop {:.1f} s, {:.0f} steps/s on {} threads; state hash {}\n", t.wall_seconds,
                   t.wall_seconds > 0 ? double(t.steps_done) / t.wall_seconds : 0.0, t.threads,
                   t.state_hash);
  return o;
}

}  // namespace gd
