// src/io/pack_file.hpp: the packing file that `granudrag pack` writes and `run` starts
// from. HDF5, H5MD-style: /particles/grains/{position (N x 3), id}, grains in id order,
// /particles/intruder/position, /packing (attributes: the system, the seed and the
// minimiser's report), /parameters/config (the resolved config, TOML), /provenance.
#pragma once
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "setup/packing.hpp"
#include "io/provenance.hpp"

namespace gd {

void write_packing(const std::string& path, const Packing& p, const Provenance& prov,
                   Overwrite policy);
// Throws h5::IoError naming the file when it is not a packing file.
Packing read_packing(const std::string& path);

// Three component arrays as rows (a_i, b_i, c_i) of an N x 3 array, for output.
std::vector<double> interleave(const Doubles& a, const Doubles& b, const Doubles& c);

// Grain arrays of `g` in id order (ids 1..N), for output.
Grains in_id_order(const Grains& g);

}  // namespace gd
