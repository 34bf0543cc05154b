// src/config/config.hpp: the run configuration. A TOML file with the sections and keys
// of docs/CONTRACTS.md ("Config keys"), overridden by `--set section.key=value`, checked
// completely before anything runs: an unknown key, a wrong type or a value out of range
// is a ConfigError that names the file and the key.
#pragma once
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/engine_params.hpp"

namespace gd {

// A vector key's value (drive.gravity): three floats, x y z.
using Vec3 = std::array<double, 3>;

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The values; their defaults, ranges and roles are in keys.cpp (one entry per key, listed by
// `granudrag config --keys`), and Config() sets every member to its key's default.
struct Config {
  struct System {
    double phi{};  // required
    double intruder_diameter{};
    double radius{};
    double length{};
    std::string wall;          // "smooth" or "bumpy"
    std::string wall_contact;  // "surface" (grains touch the wall at R) or "centre"
  } system;
  struct Contact {
    double k{};
    double zeta{};
    double friction{};              // Coulomb's mu; 0: frictionless
    double tangential_stiffness{};  // kt / k
    double tangential_damping{};    // gamma_t / zeta
  } contact;
  struct Drive {
    double force{};  // required
    // -force / N on every grain as well: the total momentum stays zero, so the system's
    // centre of mass stays at rest (the grains' drifts back at -m0 V / N, 1% of V at D 5).
    bool counterforce{};
    Vec3 gravity{};  // the acceleration of gravity (x along the pull)
  } drive;
  struct Run {
    double dt{};
    long steps{};  // steps or duration, exactly one
    double duration{};
    long seed{};
    long threads{};  // 0: OMP_NUM_THREADS or all cores
  } run;
  struct Output {
    long sample_every{};
    long snapshot_every{};    // 0: no snapshots
    long checkpoint_every{};  // 0: every 10 minutes of wall-clock time
  } output;
  struct Packing {
    double tolerance{};  // largest residual force on a grain
    long max_iterations{};
    std::string from;  // a packing HDF5 file or a LAMMPS data file
    std::string protocol;  // "quench" (FIRE from random positions) or "compress"
    double start_phi{};    // compress: the packing fraction it starts from
    long stages{};         // compress: affine steps from start_phi to phi, FIRE after each
  } packing;
  struct Engine {
    double skin{};
    double max_overlap{};  // a larger overlap stops a run (health.hpp): a grain swallowed
  } engine;

  Config();  // every key at its default (keys.cpp)

  std::string source;  // where it was read from, for messages

  long total_steps() const;
  EngineParams engine_params() const;
  Cylinder cylinder() const;  // the engine's cylinder: the radius of the surface particles touch
  std::string to_toml() const;  // every key, resolved
};

// `text` is the file's content, `source` its name for messages; each override is
// "section.key=value" with value in TOML syntax (a bare word is taken as a string).
Config parse_config(std::string_view text, const std::string& source,
                    const std::vector<std::string>& overrides = {});
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});
// The config a run or packing file stored (/parameters/config): as parse_config(), but a
// retired key (keys.hpp: retired_keys()) at one of its old values is dropped, so that the
// files of older versions still read.
Config parse_stored_config(std::string_view text, const std::string& source);

// The keys ("section.key") whose values differ between two configs, in table order
// (keys.hpp says which of them a resumed run or a drag table may differ in).
std::vector<std::string> differing_keys(const Config& a, const Config& b);

}  // namespace gd
