#include "setup/fire.hpp"

#include <algorithm>
#include <cmath>

#include "sim/observables.hpp"
#include "kernels/reduce.hpp"

namespace gd {

namespace {
// FIRE's constants as in Bitzek et al. 2006. FIRE 2.0's (delay 20, alpha 0.25) were
// tried: no faster at phi 0.645, slower at 0.62 (residual 1e-5 against 2e-6 after 1e5
// iterations, R 7.5, Lx 60, D 5).
constexpr int kDelay = 5;  // steps with P > 0 before dt may grow
constexpr double kGrow = 1.1, kShrink = 0.5, kAlphaStart = 0.1, kAlphaShrink = 0.99;

EngineParams minimiser_params(const Cylinder& cyl, const FireParams& fp) {
  EngineParams p;
  p.cylinder = cyl;
  p.law = ContactLaw{1.0, 0.0};
  p.dt = fp.dt_start;
  p.skin = fp.skin;
  p.hold_intruder = true;
  p.wall = fp.wall;
  return p;
}

PackingReport report_of(const System& s) {
  PackingReport r;
  const double n = double(s.grains().size());
  r.max_force = max_grain_force(s);
  r.max_overlap = max_overlap(s);
  r.energy_per_grain = energies(s).potential() / n;
  r.mean_contacts =
      (2.0 * grain_contacts(s) + intruder_contacts(s).count + wall_contacts(s)) / n;
  return r;
}

void store_at_rest(const System& s, Grains& grains) {
  grains = s.grains();
  std::fill(grains.vx.begin(), grains.vx.end(), 0.0);
  std::fill(grains.vy.begin(), grains.vy.end(), 0.0);
  std::fill(grains.vz.begin(), grains.vz.end(), 0.0);
  std::fill(grains.fx.begin(), grains.fx.end(), 0.0);
  std::fill(grains.fy.begin(), grains.fy.end(), 0.0);
  std::fill(grains.fz.begin(), grains.fz.end(), 0.0);
}
}  // namespace

PackingReport fire_minimize(const Cylinder& cyl, Grains& grains, const Intruder& intruder,
                            const FireParams& fp, const std::function<void(long, double)>& progress) {
  System s(minimiser_params(cyl, fp), std::move(grains), intruder);
  s.scale_velocities(0.0);
  double dt = fp.dt_start, alpha = kAlphaStart;
  int positive = 0;
  long it = 0;
  double fmax = max_grain_force(s);
  while (it < fp.max_iterations && fmax > fp.force_tolerance) {
    const Grains& g = s.grains();
    // P = F.v, |v|^2, |F|^2 in a fixed order: the packing is the same on every run.
    const auto [power, v2, f2] = ordered_sum<3>(int(g.size()), [&](int i) {
      return std::array<double, 3>{
          g.fx[i] * g.vx[i] + g.fy[i] * g.vy[i] + g.fz[i] * g.vz[i],
          g.vx[i] * g.vx[i] + g.vy[i] * g.vy[i] + g.vz[i] * g.vz[i],
          g.fx[i] * g.fx[i] + g.fy[i] * g.fy[i] + g.fz[i] * g.fz[i]};
    });
    if (power > 0.0) {
      // Steer the velocity towards the force, keeping its magnitude.
      s.mix_grain_velocities(1.0 - alpha, f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0);
      if (++positive > kDelay) {
        dt = std::min(dt * kGrow, fp.dt_max);
        alpha *= kAlphaShrink;
      }
    } else {
      // Uphill: stop, and take smaller steps.
      s.scale_velocities(0.0);
      positive = 0;
      dt *= kShrink;
      alpha = kAlphaStart;
    }
    s.set_dt(dt);
    s.step();
    fmax = max_grain_force(s);
    ++it;
    if (progress && it % 1000 == 0) progress(it, fmax);
  }
  PackingReport r = report_of(s);
  r.iterations = it;
  r.rebuilds = s.rebuilds();
  r.converged = fmax <= fp.force_tolerance;
  store_at_rest(s, grains);
  return r;
}

PackingReport packing_report(const Cylinder& cyl, const Grains& grains, const Intruder& intruder) {
  FireParams fp;
  const System s(minimiser_params(cyl, fp), grains, intruder);
  PackingReport r = report_of(s);
  r.converged = true;
  return r;
}

}  // namespace gd
