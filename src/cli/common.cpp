#include "common.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lammps_data.hpp"
#include "team.hpp"
#include "pack_file.hpp"
#include "progress.hpp"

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

FireParams fire_params(const Config& c) {
  FireParams fp;
  fp.force_tolerance = c.packing.tolerance;
  fp.max_iterations = c.packing.max_iterations;
  fp.wall = c.engine_params().wall;
  return fp;
}

PackingSpec packing_spec(const Config& c) {
  PackingSpec s;
  s.cylinder = c.cylinder();
  s.n = grain_count(c.system.phi, c.system.radius, c.system.length, c.system.intruder_diameter);
  s.phi = c.system.phi;
  s.intruder_diameter = c.system.intruder_diameter;
  s.seed = c.run.seed;
  s.protocol = c.packing.protocol == "compress" ? PackingSpec::Protocol::Compress : PackingSpec::Protocol::Quench;
  s.start_phi = c.packing.start_phi;
  s.stages = c.packing.stages;
  return s;
}

Packing prepare_packing(const Config& c) {
  const PackingSpec spec = packing_spec(c);
  const FireParams fp = fire_params(c);
  const bool compress = spec.protocol == PackingSpec::Protocol::Compress;
  Progress bar(compress ? fmt::format("FIRE x{}", spec.stages) : "FIRE", fp.max_iterations * (compress ? spec.stages : 1));
  bar.update(0);
  Packing p = make_packing(spec, fp, [&](long it, double fmax) { bar.update(it, fmt::format("max |f| {:.2e}", fmax)); });
  bar.finish();
  p.config_toml = c.to_toml();
  return p;
}

namespace {
// A packing read from a file must be of the system the config describes.
void check_matches(const Packing& p, const Config& c) {
  auto differ = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b)); };
  auto mismatch = [&](const char* key, double file, double cfg) {
    throw ConfigError(fmt::format("{}: key 'packing.from': {} has {} = {}, the config {}", c.source,
                                  p.source, key, file, cfg));
  };
  // The file holds the engine's radius (the wall's surface; system.wall_contact).
  const PackingSpec spec = packing_spec(c);
  if (differ(p.cylinder.radius, spec.cylinder.radius))
    mismatch("system.radius (the wall's surface, with system.wall_contact)", p.cylinder.radius, spec.cylinder.radius);
  if (differ(p.cylinder.length, c.system.length)) mismatch("system.length", p.cylinder.length, c.system.length);
  if (differ(p.intruder.diameter, c.system.intruder_diameter))
    mismatch("system.intruder_diameter", p.intruder.diameter, c.system.intruder_diameter);
  if (long(p.grains.size()) != spec.n)
    throw ConfigError(fmt::format("{}: key 'packing.from': {} has {} grains; phi = {} needs {}", c.source,
                                  p.source, p.grains.size(), c.system.phi, spec.n));
}

// A packing is made against its own wall (FIRE sees the bumpy wall's grains); one made
// against the other wall is allowed but is not the documented protocol.
void warn_if_other_wall(const Packing& p, const Config& c) {
  if (p.config_toml.empty()) return;  // imported: no record of its wall
  std::string made;
  try {
    made = parse_config(p.config_toml, p.source).system.wall;
  } catch (const ConfigError&) {
    return;  // a record this build does not read: nothing to compare
  }
  if (made == c.system.wall) return;
  fmt::print(stderr,
             "granudrag: warning: {} was packed against the {} wall and this run has the {} one "
             "(packings for a run are made against its wall: granudrag pack with system.wall = "
             "\"{}\")\n",
             p.source, made, c.system.wall, c.system.wall);
}
}  // namespace

Packing starting_packing(const Config& c, Provenance& prov) {
  if (c.packing.from.empty()) return prepare_packing(c);
  const std::string& path = c.packing.from;
  if (!std::filesystem::exists(path))
    throw ConfigError(c.source + ": key 'packing.from': file '" + path + "' does not exist");
  Packing p = path.ends_with(".data") ? read_lammps_data(path) : read_packing(path);
  check_matches(p, c);
  warn_if_other_wall(p, c);
  prov.inputs.emplace_back(path, file_hash(path));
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
