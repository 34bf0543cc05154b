#include "run/starting_packing.hpp"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>

#include "io/lammps_data.hpp"
#include "io/pack_file.hpp"

namespace gd {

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

long packing_work(const Config& c) {
  const PackingSpec s = packing_spec(c);
  return c.packing.max_iterations * (s.protocol == PackingSpec::Protocol::Compress ? s.stages : 1);
}

Packing make_config_packing(const Config& c, const PackingProgress& progress) {
  Packing p = make_packing(packing_spec(c), fire_params(c), progress);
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
void check_wall(const Packing& p, const Config& c, std::vector<std::string>& warnings) {
  if (p.config_toml.empty()) return;  // imported: no record of its wall
  std::string made;
  try {
    made = parse_stored_config(p.config_toml, p.source).system.wall;
  } catch (const ConfigError&) {
    return;  // a record this build does not read: nothing to compare
  }
  if (made == c.system.wall) return;
  warnings.push_back(fmt::format(
      "{} was packed against the {} wall and this run has the {} one (packings for a run are made "
      "against its wall: granudrag pack with system.wall = \"{}\")",
      p.source, made, c.system.wall, c.system.wall));
}

}  // namespace

Packing starting_packing(const Config& c, Provenance& prov, std::vector<std::string>& warnings,
                         const PackingProgress& progress) {
  if (c.packing.from.empty()) return make_config_packing(c, progress);
  const std::string& path = c.packing.from;
  if (!std::filesystem::exists(path))
    throw ConfigError(c.source + ": key 'packing.from': file '" + path + "' does not exist");
  Packing p = path.ends_with(".data") ? read_lammps_data(path) : read_packing(path);
  check_matches(p, c);
  check_wall(p, c, warnings);
  prov.inputs.emplace_back(path, file_hash(path));
  return p;
}

}  // namespace gd
