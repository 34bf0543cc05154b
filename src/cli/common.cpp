#include "cli/common.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <cstdio>

#include "cli/progress.hpp"
#include "kernels/team.hpp"

namespace gd {

int apply_threads(const Config& c) {
  if (c.run.threads > 0) omp_set_num_threads(int(c.run.threads));
  const int asked = omp_get_max_threads();
  const int threads = settle_team();  // the engine needs the whole team in every region
  if (threads < asked)
    fmt::print(stderr, "granudrag: note: OMP_THREAD_LIMIT = {} caps the threads at {} (asked for {})\n",
               omp_get_thread_limit(), threads, asked);
  return threads;
}

Packing prepare_packing(const Config& c) {
  const bool compress = packing_spec(c).protocol == PackingSpec::Protocol::Compress;
  Progress bar(compress ? fmt::format("FIRE x{}", c.packing.stages) : "FIRE", packing_work(c));
  bar.update(0);
  Packing p =
      make_config_packing(c, [&](long it, double fmax) { bar.update(it, fmt::format("max |f| {:.2e}", fmax)); });
  bar.finish();
  return p;
}

Packing starting_packing(const Config& c, Provenance& prov) {
  std::vector<std::string> warnings;
  Packing p = c.packing.from.empty() ? prepare_packing(c) : starting_packing(c, prov, warnings);
  for (const std::string& w : warnings) fmt::print(stderr, "granudrag: warning: {}\n", w);
  return p;
}

void print_packing_report(const Packing& p) {
  const PackingReport& r = p.report;
  fmt::print("packing: N = {} grains, phi = {}, R = {}, Lx = {}, D = {}, seed {}\n", p.grains.size(),
             p.phi, p.cylinder.radius, p.cylinder.length, p.intruder.diameter, p.seed);
  fmt::print("  FIRE: {} iterations ({} list builds), {}\n", r.iterations, r.rebuilds,
             r.converged ? fmt::format("converged (max |f| <= {:.1e})", p.tolerance)
                         : fmt::format("NOT converged to {:.1e}", p.tolerance));
  fmt::print("  largest residual force {:.3e}, largest overlap {:.3e}\n", r.max_force, r.max_overlap);
  fmt::print("  mean contact number {:.3f}, elastic energy per grain {:.3e}\n", r.mean_contacts,
             r.energy_per_grain);
}

void warn_if_unconverged(const Packing& p) {
  if (p.report.converged) return;
  std::fflush(stdout);  // after the report, in logs that hold both streams
  fmt::print(stderr,
             "granudrag: warning: the packing is not converged: FIRE stopped after {} iterations with a "
             "largest residual force of {:.2e}, above packing.tolerance = {:.1e} (raise "
             "packing.max_iterations); a run from it starts with that force unbalanced\n",
             p.report.iterations, p.report.max_force, p.tolerance);
}

}  // namespace gd
