// src/cli/common.hpp: what the subcommands share: the thread count, and getting a
// packing (src/run/starting_packing.hpp) with its progress and warnings shown.
#pragma once
#include "config/config.hpp"
#include "setup/packing.hpp"
#include "io/provenance.hpp"
#include "run/starting_packing.hpp"

namespace gd {

// Applies `[run] threads` (0 leaves OMP_NUM_THREADS or all cores) and returns the count.
int apply_threads(const Config& c);

// Makes the config's packing with FIRE, showing progress.
Packing prepare_packing(const Config& c);

// starting_packing (starting_packing.hpp) with progress shown and warnings printed.
Packing starting_packing(const Config& c, Provenance& prov);

void print_packing_report(const Packing& p);
// A warning on stderr when the packing's energy minimisation stopped short of its tolerance.
void warn_if_unconverged(const Packing& p);

}  // namespace gd
