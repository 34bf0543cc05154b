#include "config/keys.hpp"

#include <fmt/core.h>

#include <cmath>
#include <type_traits>

namespace gd {

namespace {

// The slot of a key: the member `M` of the section `S` of a Config.
template <auto S, auto M>
Slot member(Config& c) {
  return &(c.*S.*M);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

using namespace role;

// Every key the file may hold; the order is the order of to_toml() and of the listing.
// A new key is one entry here (and its member in Config); a condition that involves
// another key goes into check() in config.cpp, and is named in `relation`.
const std::vector<ConfigKey>& table() {
  static const std::vector<ConfigKey> keys = {
      {.section = "system", .name = "phi", .def = 0.0, .required = true,
       .min = 0.0, .max = 0.74, .min_open = true, .max_open = true,
       .roles = point | packing,
       .description = "packing fraction of the grains (docs/MODEL.md: N = round(phi (6 R^2 Lx - D^3)))",
       .bind = member<&Config::system, &Config::System::phi>},
      {.section = "system", .name = "intruder_diameter", .def = 5.0,
       .min = 0.0, .min_open = true,
       .roles = point | packing,
       .description = "intruder diameter D (grain diameters)",
       .bind = member<&Config::system, &Config::System::intruder_diameter>},
      {.section = "system", .name = "radius", .def = 7.5,
       .min = 0.0, .min_open = true,
       .roles = model | packing,
       .description = "radius R of the cylinder (grain diameters)",
       .relation = "at least intruder_diameter / 2 + 1 (the intruder and a grain beside it)",
       .bind = member<&Config::system, &Config::System::radius>},
      {.section = "system", .name = "length", .def = 60.0,
       .min = 0.0, .min_open = true,
       .roles = model | packing,
       .description = "length Lx of the cylinder along the pull, periodic (grain diameters)",
       .relation = "at least 3 (1 + engine.skin) and intruder_diameter + 1",
       .bind = member<&Config::system, &Config::System::length>},
      {.section = "system", .name = "wall", .def = std::string_view("smooth"),
       .choices = {"smooth", "bumpy"},
       .roles = model | packing,
       .description = "the cylinder's wall: smooth (radial forces only) or bumpy (lined with fixed "
                      "grains, which take axial momentum; ARCHITECTURE.md \"Friction, the bumpy wall, gravity\")",
       .bind = member<&Config::system, &Config::System::wall>},
      {.section = "system", .name = "wall_contact", .def = std::string_view("surface"),
       .choices = {"surface", "centre"},
       .roles = model | packing,
       .description = "where the smooth wall at R meets a particle: surface (a grain touches it when "
                      "its surface reaches R) or centre (when its centre does: the wall's surface "
                      "sits at R + 1/2 for every particle, and N still counts from R)",
       .relation = "centre only with system.wall = smooth",
       .bind = member<&Config::system, &Config::System::wall_contact>},
      {.section = "contact", .name = "k", .def = 1.0,
       .min = 0.0, .min_open = true,
       .roles = model,
       .description = "contact stiffness of the linear spring (units: grain mass, diameter)",
       .bind = member<&Config::contact, &Config::Contact::k>},
      {.section = "contact", .name = "zeta", .def = 0.1,
       .min = 0.0,
       .roles = model,
       .description = "damping coefficient of the contact's dashpot",
       .bind = member<&Config::contact, &Config::Contact::zeta>},
      {.section = "contact", .name = "friction", .def = 0.0,
       .min = 0.0,
       .roles = model,
       .description = "Coulomb friction coefficient mu between grains, intruder and bumpy wall "
                      "(0: frictionless; > 0: tangential spring and dashpot with sliding history, "
                      "grains rotate; packings are made frictionless)",
       .bind = member<&Config::contact, &Config::Contact::friction>},
      {.section = "contact", .name = "tangential_stiffness", .def = 2.0 / 7.0,
       .min = 0.0, .min_open = true,
       .roles = model,
       .description = "tangential spring kt as a fraction of contact.k (with friction)",
       .bind = member<&Config::contact, &Config::Contact::tangential_stiffness>},
      {.section = "contact", .name = "tangential_damping", .def = 0.5,
       .min = 0.0,
       .roles = model,
       .description = "tangential dashpot gamma_t as a fraction of contact.zeta (with friction; "
                      "LAMMPS's xgammat)",
       .bind = member<&Config::contact, &Config::Contact::tangential_damping>},
      {.section = "drive", .name = "force", .def = 0.0, .required = true,
       .roles = point,
       .description = "the force F_ex pulling the intruder along +x",
       .bind = member<&Config::drive, &Config::Drive::force>},
      {.section = "drive", .name = "counterforce", .def = false,
       .roles = model,
       .description = "also -force / N on every grain: the momentum-conserving drive (the centre "
                      "of mass stays at rest)",
       .bind = member<&Config::drive, &Config::Drive::counterforce>},
      {.section = "drive", .name = "gravity", .def = Vec3{0.0, 0.0, 0.0},
       .roles = model,
       .description = "acceleration of gravity [x, y, z] on grains and intruder (x: along the pull; "
                      "packings are made without it)",
       .bind = member<&Config::drive, &Config::Drive::gravity>},
      {.section = "run", .name = "dt", .def = 1e-3,
       .min = 0.0, .min_open = true,
       .roles = model,
       .description = "time step",
       .relation = "a grain contact lasts at least 20 steps (at the contact.k)",
       .bind = member<&Config::run, &Config::Run::dt>},
      {.section = "run", .name = "steps", .def = 0L,
       .min = 0.0,
       .roles = length | resume,
       .description = "steps to run",
       .relation = "exactly one of run.steps and run.duration, positive",
       .bind = member<&Config::run, &Config::Run::steps>},
      {.section = "run", .name = "duration", .def = 0.0,
       .min = 0.0,
       .roles = length | resume,
       .description = "time to run (steps = duration / dt, rounded)",
       .relation = "exactly one of run.steps and run.duration, positive",
       .bind = member<&Config::run, &Config::Run::duration>},
      {.section = "run", .name = "seed", .def = 1L,
       .min = 0.0,
       .roles = ensemble | packing,
       .description = "seed of the packing's random placement; an ensemble member",
       .bind = member<&Config::run, &Config::Run::seed>},
      {.section = "run", .name = "threads", .def = 0L,
       .min = 0.0, .max = 4096.0,
       .roles = tuning | resume,
       .description = "OpenMP threads (0: OMP_NUM_THREADS, else all cores); recorded in the output",
       .bind = member<&Config::run, &Config::Run::threads>},
      {.section = "output", .name = "sample_every", .def = 100L,
       .min = 1.0,
       .roles = output,
       .description = "steps between samples of the observables",
       .bind = member<&Config::output, &Config::Output::sample_every>},
      {.section = "output", .name = "snapshot_every", .def = 0L,
       .min = 0.0,
       .roles = output,
       .description = "steps between snapshots of every grain (0: none)",
       .bind = member<&Config::output, &Config::Output::snapshot_every>},
      {.section = "output", .name = "checkpoint_every", .def = 0L,
       .min = 0.0,
       .roles = output | resume,
       .description = "steps between checkpoints (0: every 10 minutes of wall-clock time)",
       .bind = member<&Config::output, &Config::Output::checkpoint_every>},
      {.section = "packing", .name = "tolerance", .def = 1e-9,
       .min = 0.0, .min_open = true,
       .roles = packing | resume,
       .description = "FIRE stops when the largest residual force on a grain is below this",
       .bind = member<&Config::packing, &Config::Packing::tolerance>},
      {.section = "packing", .name = "max_iterations", .def = 200000L,
       .min = 1.0,
       .roles = packing | resume,
       .description = "FIRE stops after this many iterations (converged or not)",
       .bind = member<&Config::packing, &Config::Packing::max_iterations>},
      {.section = "packing", .name = "from", .def = std::string_view(""),
       .roles = packing | resume,
       .description = "start from this packing (HDF5 from granudrag pack, or a LAMMPS data file) "
                      "instead of making one (\"\": make one)",
       .bind = member<&Config::packing, &Config::Packing::from>},
      {.section = "packing", .name = "protocol", .def = std::string_view("quench"),
       .choices = {"quench", "compress"},
       .roles = model | packing,
       .description = "how a packing is made: quench (random positions at phi, FIRE) or compress "
                      "(random positions at start_phi in a cylinder scaled up, then `stages` "
                      "affine compressions to phi, FIRE after each: a slower protocol, which "
                      "jams at a higher phi)",
       .bind = member<&Config::packing, &Config::Packing::protocol>},
      {.section = "packing", .name = "start_phi", .def = 0.5,
       .min = 0.0, .max = 0.74, .min_open = true, .max_open = true,
       .roles = model | packing,
       .description = "compress: the packing fraction of the first placement",
       .relation = "below system.phi when packing.protocol = compress",
       .bind = member<&Config::packing, &Config::Packing::start_phi>},
      {.section = "packing", .name = "stages", .def = 20L,
       .min = 1.0,
       .roles = model | packing,
       .description = "compress: the affine compressions from start_phi to phi (equal ratios of "
                      "phi), each followed by FIRE; more stages, a slower compression",
       .bind = member<&Config::packing, &Config::Packing::stages>},
      {.section = "engine", .name = "skin", .def = 0.05,
       .min = 0.0, .max = 1.0, .min_open = true,
       .roles = tuning,
       .description = "neighbour-list skin (grain diameters)",
       .bind = member<&Config::engine, &Config::Engine::skin>},
      {.section = "engine", .name = "max_overlap", .def = 1.0,
       .min = 0.0, .max = 5.0, .min_open = true,
       .roles = limit,
       .description = "a larger overlap (grain diameters) stops the run: a grain swallowed",
       .bind = member<&Config::engine, &Config::Engine::max_overlap>},
  };
  return keys;
}

constexpr RoleInfo kRoles[] = {
    {model, "model",
     "defines the physics of a model: runs that differ in it are different models (the drag "
     "table refuses to mix them)"},
    {point, "point", "the physics of one point of a model: labels a drag-table row"},
    {ensemble, "ensemble", "an ensemble member: runs that differ only in it are averaged in a row"},
    {length, "length", "how long the run is"},
    {packing, "packing",
     "the packing is made from it: runs that agree on these share a packing"},
    {output, "output", "what is written, never the trajectory"},
    {tuning, "tuning",
     "speed only: the same physics (bit for bit at the same values; the thread count is "
     "recorded in the output)"},
    {limit, "limit", "a safety limit: stops a run, never changes its trajectory"},
    {resume, "resume", "may change when a run is resumed"},
};

std::string number_text(double v) {
  std::string s = fmt::format("{}", v);
  if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string number_text(long v) { return fmt::format("{}", v); }

std::string number_text(const Vec3& v) {
  // (One format, not "[" + ...: GCC 12 warns falsely on that chain, -Wrestrict.)
  return fmt::format("[{}, {}, {}]", number_text(v[0]), number_text(v[1]), number_text(v[2]));
}

std::string quoted(std::string_view s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') q += '\\';
    q += ch;
  }
  return q + "\"";
}

}  // namespace

Config::Config() {
  for (const ConfigKey& k : table())
    std::visit(
        [&](auto* slot) {
          using T = std::remove_pointer_t<decltype(slot)>;
          if constexpr (std::is_same_v<T, std::string>)
            *slot = std::string(std::get<std::string_view>(k.def));
          else
            *slot = std::get<T>(k.def);
        },
        k.bind(*this));
}

std::span<const RoleInfo> config_roles() { return kRoles; }

const char* type_name(KeyType t) {
  switch (t) {
    case KeyType::real: return "float";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::string: return "string";
    case KeyType::vector: return "vector";
  }
  return "?";
}

std::span<const ConfigKey> config_keys() { return table(); }

std::span<const RetiredKey> retired_keys() {
  static const RetiredKey keys[] = {
      {"engine", "strategy", {"full"},
       "one force path is left (the full list; the half-list paths were retired at 0.70x its "
       "speed, bench/LOG.md)"},
      {"engine", "steps_per_sweep", {"0", "1"},
       "one fused step per sweep is the only one left (two were 0.92-0.95x its speed, "
       "bench/LOG.md)"},
  };
  return keys;
}

const RetiredKey* find_retired_key(std::string_view section, std::string_view name) {
  for (const RetiredKey& k : retired_keys())
    if (k.section == section && k.name == name) return &k;
  return nullptr;
}

const ConfigKey* find_config_key(std::string_view section, std::string_view name) {
  for (const ConfigKey& k : table())
    if (k.section == section && k.name == name) return &k;
  return nullptr;
}

const ConfigKey* find_config_key(std::string_view key) {
  const auto dot = key.find('.');
  if (dot == std::string_view::npos) return nullptr;
  return find_config_key(key.substr(0, dot), key.substr(dot + 1));
}

bool key_has_role(std::string_view key, unsigned r) {
  const ConfigKey* k = find_config_key(key);
  return k && k->has(r);
}

std::vector<std::string> keys_with_role(unsigned r) {
  std::vector<std::string> out;
  for (const ConfigKey& k : table())
    if (k.has(r)) out.push_back(k.key());
  return out;
}

std::vector<std::string_view> role_names(unsigned roles) {
  std::vector<std::string_view> out;
  for (const RoleInfo& r : kRoles)
    if (roles & r.bit) out.push_back(r.name);
  return out;
}

bool ConfigKey::bounded() const {
  const bool number = type() == KeyType::real || type() == KeyType::integer;
  return number && (std::isfinite(min) || std::isfinite(max));
}

std::string ConfigKey::range_text() const {
  auto num = [&](double v) {
    return type() == KeyType::integer ? number_text(long(v)) : fmt::format("{}", v);
  };
  if (!choices.empty()) {
    std::string s;
    for (std::string_view c : choices) s += (s.empty() ? "" : ", ") + quoted(c);
    return s;
  }
  if (type() != KeyType::real && type() != KeyType::integer) return "";
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi)
    return fmt::format("{}{}, {}{}", min_open ? "(" : "[", num(min), num(max), max_open ? ")" : "]");
  if (lo) return fmt::format("{} {}", min_open ? ">" : ">=", num(min));
  if (hi) return fmt::format("{} {}", max_open ? "<" : "<=", num(max));
  return "any";
}

std::string ConfigKey::refusal(const Slot& v) const {
  auto outside = [&](double x) {
    return x < min || (min_open && x == min) || x > max || (max_open && x == max);
  };
  auto must = [&]() {
    const bool lo = std::isfinite(min), hi = std::isfinite(max);
    return (lo && hi ? "must lie in " : "must be ") + range_text();
  };
  if (auto* d = std::get_if<double*>(&v)) {
    if (!std::isfinite(**d))
      return bounded() ? must() + ", got " + number_text(**d) : "must be a finite number";
    if (outside(**d)) return must() + ", got " + number_text(**d);
  } else if (auto* l = std::get_if<long*>(&v)) {
    if (outside(double(**l))) return must() + ", got " + number_text(**l);
  } else if (auto* a = std::get_if<Vec3*>(&v)) {
    for (double x : **a)
      if (!std::isfinite(x)) return "must hold three finite numbers";
  } else if (auto* s = std::get_if<std::string*>(&v)) {
    if (choices.empty()) return "";
    for (std::string_view c : choices)
      if (**s == c) return "";
    return (choices.size() == 1 ? "must be " : "must be one of ") + range_text() + ", got " +
           quoted(**s);
  }
  return "";
}

std::string value_text(const Slot& v) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>)
          return *p ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>)
          return quoted(*p);
        else
          return number_text(*p);
      },
      v);
}

std::string default_text(const ConfigKey& k) {
  return std::visit(
      [](const auto& d) -> std::string {
        using T = std::decay_t<decltype(d)>;
        if constexpr (std::is_same_v<T, bool>)
          return d ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string_view>)
          return quoted(d);
        else
          return number_text(d);
      },
      k.def);
}

}  // namespace gd
