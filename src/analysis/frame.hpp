// src/analysis/frame.hpp: the intruder's track in the packing's frame and in the lab.
//
// The smooth wall exerts only radial forces and the axis is periodic, so with the plain
// drive nothing takes axial momentum out of the system: P_x = F_ex t, and the grains'
// centre of mass accelerates for the whole run. The drag's V, P(dx), the spectrum and the
// stick-slip intervals are therefore measured relative to the grains' centre of mass (the
// packing's frame, docs/MODEL.md); the lab-frame track is kept beside it.
//
// Where a run file recorded the centre of mass (observables/grains/center_of_mass) it is
// used as recorded. An older file without it is reconstructed from momentum conservation,
// exact for velocity Verlet when the grains and the intruder start at rest and the drive
// is the plain one: N V_g + m0 v = F_ex t and N X_g + m0 x = const + F_ex t^2 / 2.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "io/run_file.hpp"

namespace gd {

struct FrameError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct IntruderTrack {
  std::vector<double> x, vx;  // at the record's steps; x unwrapped
};

struct Frames {
  IntruderTrack packing;  // x - X_g, v - V_g (X_g up to a constant where reconstructed)
  IntruderTrack lab;      // as recorded
  std::string com_source;  // "recorded" or "reconstructed from P_x = F_ex t"
};

// The tracks of record r (its intruder's mass r.intruder_mass), driven with or without the
// counterforce. Throws FrameError where an old record cannot be reconstructed (its first
// sample is not a start from rest at step 0, or it was run with the counterforce).
Frames intruder_frames(const RunRecord& r, bool counterforce);

}  // namespace gd
