#include "demo.hpp"

#include <fmt/core.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "fire.hpp"
#include "models.hpp"
#include "observables.hpp"
#include "packing.hpp"
#include "state_hash.hpp"
#include "system.hpp"

namespace gd {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int run_demo(const Config& c, long relax_steps) {
  if (c.run.threads > 0) omp_set_num_threads(int(c.run.threads));
  const EngineParams p = c.engine_params();
  const Cylinder& cyl = p.cylinder;
  const double D = c.system.intruder_diameter, phi = c.system.phi;
  const long n = grain_count(phi, cyl.radius, cyl.length, D);
  const long steps = c.total_steps();
  fmt::print("granudrag demo ({}): phi = {}, D = {}, R = {}, Lx = {}: N = {} grains, {} threads\n",
             c.source, phi, D, cyl.radius, cyl.length, n, omp_get_max_threads());

  auto t0 = Clock::now();
  auto [grains, intruder] = random_placement(cyl, n, D, std::uint64_t(c.run.seed));
  FireParams fp;
  fp.force_tolerance = c.packing.tolerance;
  fp.max_iterations = relax_steps;
  const PackingReport rr = fire_minimize(cyl, grains, intruder, fp);
  fmt::print("FIRE: {} iterations ({:.1f} s): max force {:.2e}, max overlap {:.2e}, "
             "energy/grain {:.2e}\n",
             rr.iterations, seconds_since(t0), rr.max_force, rr.max_overlap, rr.energy_per_grain);

  System s(p, std::move(grains), intruder);

  const bool tty = isatty(fileno(stdout));
  const long chunk = 500, log_every = tty ? chunk : std::max(chunk, steps / 10);
  double x_half = s.intruder_unwrapped_x(), t_half = 0;
  t0 = Clock::now();
  const long half = steps / 2;
  long next_log = log_every;
  for (long done = 0; done < steps;) {
    // Chunks stop at the half-way step so that the second half starts exactly there.
    const long m = std::min(chunk, (done < half ? half : steps) - done);
    s.advance(m);
    done += m;
    if (done == half) x_half = s.intruder_unwrapped_x(), t_half = s.time();
    if (done >= next_log || done == steps) {
      while (next_log <= done) next_log += log_every;
      const double el = seconds_since(t0), rate = double(done) / el;
      fmt::print("{}step {:>9}/{}  {:8.0f} steps/s  ETA {:6.1f} s  v_x = {:+.4f}{}", tty ? "\r" : "",
                 done, steps, rate, double(steps - done) / rate, s.intruder().vx,
                 tty ? "" : "\n");
      std::fflush(stdout);
    }
  }
  const double wall = seconds_since(t0);
  if (tty) fmt::print("\n");
  // The second half of the run stands in for the steady state (analysis comes with `analyze`).
  const double V = (s.intruder_unwrapped_x() - x_half) / (s.time() - t_half);
  const DragModels m = drag_models(p.law, D, phi, V);
  const IntruderContacts ic = intruder_contacts(s);
  fmt::print("time loop: {:.2f} s, {:.0f} steps/s, {:.1f} ns per particle-step, {} rebuilds\n",
             wall, double(steps) / wall, 1e9 * wall / (double(steps) * double(n + 1)),
             s.rebuilds());
  fmt::print("V (second half) = {:.5f}; drag F_ex = {}; F_c now = {:.4f} over {} contacts\n", V,
             p.external_force, ic.fc, ic.count);
  fmt::print("collision model F = {:.4f}, linear law F = {:.4f} (e = {:.3f} for the "
             "intruder-grain pair)\n",
             m.collision, m.linear, m.restitution);
  fmt::print("force strategy {}; state hash {}\n", strategy_name(p.strategy), hash_hex(s.hash()));
  return 0;
}

}  // namespace gd
