// src/cli/packing_structure.hpp: `granudrag analyze PACK.h5 --profile`: what a packing is
// like inside, the measurements that place it relative to its jamming point. The radial
// profile phi(rho) in shells of --bin-width from the axis to the wall's surface (the grains'
// volume split exactly between shells, the intruder's part of each shell left out), phi
// over the core (rho < surface - --core-margin) and over the whole cylinder, FIRE's contact
// number and energy per grain, and the bond-orientational order (structure.hpp: Q6, the
// mean q6, the fraction of crystal-like grains), as text or one JSON object.
#pragma once
#include <string>

namespace gd {

int packing_structure_command(const std::string& pack_file, double bin_width, double core_margin, bool json);

}  // namespace gd
