// src/io/xdmf.hpp: an XDMF 3 description of a run file's snapshots, so that ParaView or
// VisIt can open the grains (and the intruder) as a time series without a copy of the
// data. Owns the XML layout only; the data stay in the HDF5 run file (run_file.hpp).
//
// RUN.xdmf (beside RUN.h5: the run file's name with its extension replaced) holds, in one
// Domain:
//   Grid "grains"   GridType Collection, CollectionType Temporal, one Uniform grid per
//                   snapshot f: <Time Value = /particles/grains/position/time[f]>, a
//                   Polyvertex topology of N points, Geometry XYZ = the hyperslab
//                   (start f 0 0, stride 1 1 1, count 1 N 3) of
//                   /particles/grains/position/value, and a node attribute "velocity"
//                   (Vector) = the same hyperslab of /particles/grains/velocity/value;
//   Grid "intruder" the same for /particles/intruder/{position,velocity}/value (one point
//                   per frame, hyperslab (f 0, 1 1, 1 3)), with the diameter as a
//                   constant attribute.
// The HDF5 file is referenced by its file name only (relative to the XDMF file), so the
// pair can be moved together. Written atomically (AtomicFile). A run without snapshots
// (output.snapshot_every = 0) is an IoError.
#pragma once
#include <string>

#include "io/atomic_file.hpp"

namespace gd {

// The path of the XDMF file that describes `run_h5`.
std::string xdmf_path(const std::string& run_h5);

// Writes xdmf_path(run_h5); returns the number of frames described.
long write_xdmf(const std::string& run_h5, Overwrite policy = Overwrite::Allow);

}  // namespace gd
