// src/cli/common.hpp: what the subcommands share: the thread count, and getting a
// packing (read from `[packing] from` or made on the spot).
#pragma once
#include "config.hpp"
#include "packing.hpp"
#include "provenance.hpp"

namespace gd {

// Applies `[run] threads` (0 leaves OMP_NUM_THREADS or all cores) and returns the count.
int apply_threads(const Config& c);

FireParams fire_params(const Config& c);
// What the config's packing is made of (N from phi and R, the engine's cylinder) and how.
PackingSpec packing_spec(const Config& c);

// Makes the config's packing with FIRE, showing progress.
Packing prepare_packing(const Config& c);

// The packing a run starts from: `[packing] from` (a packing HDF5 file or a LAMMPS data
// file), checked against the config's system, or a new one. Records the input's hash.
Packing starting_packing(const Config& c, Provenance& prov);

void print_packing_report(const Packing& p);
// A warning on stderr when the packing's energy minimisation stopped short of its tolerance.
void warn_if_unconverged(const Packing& p);

}  // namespace gd
