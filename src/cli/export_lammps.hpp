// src/cli/export_lammps.hpp: `granudrag export-lammps PACK.h5 -o FILE.data [--force]`:
// a packing file as a LAMMPS data file (atom_style sphere), for bench/lammps/in.drag, with
// the bumpy wall's grains when the packing was made against one (bench/lammps/in.friction).
#pragma once
#include <string>

namespace gd {
int export_lammps_command(const std::string& pack_h5, const std::string& out, bool force);
}
