// src/sim/restart_state.hpp: the state a run continues from, as plain data (the run file's
// /restart holds it; src/io reads it without the engine).
#pragma once
#include <array>
#include <cstdint>

#include "kernels/history_records.hpp"
#include "kernels/particles.hpp"

namespace gd {

// Everything a System needs to continue bit for bit: the arrays in memory order, the
// positions at the last list build (the lists are rebuilt from them, which reproduces
// them exactly), the forces of the last step (the dashpot saw half-step velocities, so
// they cannot be recomputed from the stored ones) and the counters.
struct RestartState {
  Grains grains;
  Doubles ref_x, ref_y, ref_z;
  Intruder intruder;
  std::array<double, 3> ref_intruder{};
  long steps = 0, rebuilds = 0;
  std::int64_t grain_images = 0;   // System::grain_images()
  // Friction: the contacts' sliding histories by ids (the spins are in grains and intruder).
  HistoryRecords history;
};

}  // namespace gd
