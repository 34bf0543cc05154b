// src/io/lammps_data.hpp: packings as LAMMPS data files (atom_style sphere), so the same
// initial state can be run by LAMMPS (bench/lammps/in.drag) and by granudrag.
//
// Layout written: a comment line recording granudrag, R, Lx, D, phi, N and the seed; the
// counts (N + 1 atoms, 2 atom types); the box x 0..Lx (periodic), y and z -R..R; an
// `Atoms # sphere` section of `id type diameter density x y z ix iy iz` lines (grains:
// type 1, ids 1..N, diameter 1; the intruder: type 2, id N + 1, diameter D; density 6/pi
// for both, so a grain has mass 1 and the intruder D^3; the intruder's image count along
// x is its ix); a `Velocities` section of `id vx vy vz wx wy wz` lines. Numbers are
// written with %.17g, so reading the file back gives the same doubles.
//
// With a bumpy wall (bumpy_wall.hpp) its grains follow as type 3 (ids N + 2 on, diameter
// 1, at rest) and the box's y and z run from -2R to 2R, so that they lie inside it and
// R = yhi / 2 exactly (bench/lammps/in.friction); read_lammps_data does not take such files.
#pragma once
#include <string>

#include "io/atomic_file.hpp"
#include "kernels/bumpy_wall.hpp"
#include "setup/packing.hpp"

namespace gd {

// Grains in id order. Atomic: the file appears whole or not at all.
void write_lammps_data(const std::string& path, const Packing& p, Overwrite policy,
                       const BumpyWall* wall = nullptr);

// Reads an atom_style sphere data file (such as write_lammps_data or LAMMPS's write_data
// makes). The intruder is the one atom of type 2; the grains (type 1, diameter 1, mass 1)
// get ids 1..N in the order of their ids in the file. R and Lx come from the box (x
// periodic, y and z from -R to R), phi from docs/MODEL.md's formula phi = N / (6 R^2 Lx - D^3),
// the seed from a granudrag comment line (else 0). The intruder's mass is D^3 when its
// density is 6/pi (to 1e-12), else (pi/6) D^3 density. A Velocities section is optional
// (absent: all at rest). Any malformed input throws h5::IoError("FILE:LINE: ...").
Packing read_lammps_data(const std::string& path);

}  // namespace gd
