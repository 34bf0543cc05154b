// src/setup/fire.hpp: energy minimisation of a packing by FIRE (Bitzek et al., PRL 97,
// 170201, 2006), the jamming protocol of docs/MODEL.md: conservative contacts (zeta = 0), the
// intruder held in place, until the largest force on a grain is below a tolerance.
#pragma once
#include <functional>

#include "kernels/particles.hpp"
#include "sim/system.hpp"

namespace gd {

struct FireParams {
  double force_tolerance = 1e-9;  // stop when max |f| on a grain is below this
  long max_iterations = 200000;
  // k = m = 1: a jammed packing's fastest mode has omega ~ 3.5, so Verlet is stable up to
  // dt ~ 0.57; 1.0 was seen to blow up, 0.5 and 0.6 converge.
  double dt_start = 0.05, dt_max = 0.5;
  double skin = 0.3;                     // large early moves: rebuild less often
  // The wall the grains are packed against (system.wall). Packings are always made
  // frictionless and without gravity, whatever the run then switches on.
  EngineParams::Wall wall = EngineParams::Wall::Smooth;
};

// What `granudrag pack` reports of a packing.
struct PackingReport {
  long iterations = 0;
  long rebuilds = 0;  // neighbour-list builds during the minimisation
  bool converged = false;
  double max_force = 0;         // largest |f| on a grain
  double max_overlap = 0;       // largest grain-grain, grain-intruder or grain-wall overlap
  double mean_contacts = 0;     // (2 grain-grain + grain-intruder + grain-wall) / N
  double energy_per_grain = 0;  // elastic energy / N
};

// Minimises in place; the grains end at rest with zero forces stored.
// `progress` (may be empty) is called every 1000 iterations with (iteration, max |f|).
PackingReport fire_minimize(const Cylinder& cyl, Grains& grains, const Intruder& intruder,
                            const FireParams& fp,
                            const std::function<void(long, double)>& progress = {});

// The report of a packing as it stands (no minimisation).
PackingReport packing_report(const Cylinder& cyl, const Grains& grains, const Intruder& intruder);

}  // namespace gd
