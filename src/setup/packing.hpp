// src/setup/packing.hpp: initial states. The grain count of docs/MODEL.md and the random
// placement of grains in the cylinder outside the intruder (FIRE, fire.hpp, then
// removes the overlaps).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "setup/fire.hpp"
#include "kernels/geometry.hpp"
#include "kernels/particles.hpp"

namespace gd {

// N = round(phi (6 R^2 Lx - D^3)), from phi = (pi/6) N / (pi R^2 Lx - (pi/6) D^3).
long grain_count(double phi, double radius, double length, double intruder_diameter);

// Grains (ids 1..n) uniform in the cylinder with centres inside radius R - 1/2 and
// outside the intruder's contact sphere; the intruder (mass D^3) at the axis, x = Lx/2.
// Overlaps between grains are allowed. All at rest.
std::pair<Grains, Intruder> random_placement(const Cylinder& cyl, long n, double intruder_diameter,
                                             std::uint64_t seed);

// An initial state: grains at rest around the intruder, with how it was made.
struct Packing {
  Cylinder cylinder;
  Grains grains;  // any memory order; ids 1..N
  Intruder intruder;
  double phi = 0;
  long seed = 0;
  double tolerance = 0;
  PackingReport report;
  std::string config_toml;  // the resolved config that made it (empty if imported)
  std::string source;       // the file it was read from, for messages
};

// What a packing is made of, and how.
struct PackingSpec {
  Cylinder cylinder;  // the engine's: its radius is the surface the particles touch
  long n = 0;         // grains (grain_count from the nominal radius)
  double phi = 0;     // nominal, recorded with the packing
  double intruder_diameter = 1;
  long seed = 1;
  // quench: random positions in `cylinder`, FIRE. compress: random positions in the cylinder
  // scaled by s0 = (phi / start_phi)^(1/3) (radius and length; the particles keep their
  // size), then `stages` affine compressions by equal ratios of s down to 1, FIRE after each.
  enum class Protocol { Quench, Compress } protocol = Protocol::Quench;
  double start_phi = 0.5;
  long stages = 20;
};

// A packing by its protocol; FIRE's report is the last minimisation's, with the iterations
// and list builds of all of them. `progress` gets (iterations so far, max |f|).
Packing make_packing(const PackingSpec& spec, const FireParams& fp,
                     const std::function<void(long, double)>& progress = {});

}  // namespace gd
