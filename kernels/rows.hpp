// kernels/rows.hpp: what the row loops of a pass read and write, as a few small views
// instead of raw pointers: the packed grain state with the blocked full list (RowsView),
// the grains a call covers (GrainRange) and where their forces go (ChunkForces).
#pragma once
#include "kernels/geometry.hpp"

namespace gd {

// Doubles per grain in the packed state (x y z 0 vx vy vz 0, pair_kernel.hpp) and in the
// spin rows (wx wy wz 0, friction.hpp).
inline constexpr int kPackedWidth = 8;
inline constexpr int kSpinWidth = 4;

struct RowsView {
  const double* packed;      // n + 1 rows of kPackedWidth; row n is the sentinel
  const double* spins;       // with friction: n + 1 rows of kSpinWidth, row n zero; else null
  const int* block_start;    // NeighborList::block_start()
  const int* block_index;    // NeighborList::block_index()
  int n;                     // grains
  int ahead;                 // prefetch distance (prefetch_ahead()); 0: none
  Cylinder cyl;
};

// Grains [first, last); first is a whole block (kGrainBlock) where a row loop takes it.
struct GrainRange {
  int first, last;
};

// The forces on the grains of a GrainRange, grain i at [i - first]; with friction also
// the torques (else they are not touched).
struct ChunkForces {
  double *fx, *fy, *fz;
  double *tx, *ty, *tz;
};

}  // namespace gd
