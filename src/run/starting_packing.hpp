// src/run/starting_packing.hpp: the packing a run or `granudrag pack` starts from, from its
// config: what it is made of (N from phi and R, the engine's cylinder, the protocol), made
// with FIRE, or read from `[packing] from` (a packing file or a LAMMPS data file) and
// checked against the config's system. The front end only shows the progress and prints
// the warnings.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "setup/packing.hpp"
#include "io/provenance.hpp"

namespace gd {

FireParams fire_params(const Config& c);
// What the config's packing is made of and how.
PackingSpec packing_spec(const Config& c);

// FIRE's progress: (iterations over all stages so far, the largest force now).
using PackingProgress = std::function<void(long, double)>;
// The FIRE iterations the progress counts up to (max_iterations, times the stages of a
// compression).
long packing_work(const Config& c);

// Makes the config's packing (make_packing), its config recorded in it.
Packing make_config_packing(const Config& c, const PackingProgress& progress = {});

// `[packing] from` checked against the config (ConfigError naming the key: another
// cylinder, intruder or grain count; a file that does not exist), its hash recorded in
// `prov`; or a new packing. `warnings` gets what the user should know (a packing made
// against the other wall).
Packing starting_packing(const Config& c, Provenance& prov, std::vector<std::string>& warnings,
                         const PackingProgress& progress = {});

}  // namespace gd
