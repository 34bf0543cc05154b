// kernels/particles.hpp: the structure-of-arrays store of the grains (all of diameter 1,
// mass 1) and the intruder, a single large particle kept apart from the grain arrays.
// Grains carry a stable id (1..N; the intruder is id 0) so output can be written in
// id order whatever the memory order is.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "aligned.hpp"

namespace gd {

struct Grains {
  Doubles x, y, z, vx, vy, vz, fx, fy, fz;
  Ints id;

  std::size_t size() const { return x.size(); }
  std::size_t bytes() const;  // heap bytes of all arrays
  void resize(std::size_t n);
  // Reorder every array so that new slot s holds the grain that was at old slot order[s].
  // scratch is reused between calls to avoid allocation at rebuilds.
  void permute(std::span<const int> order, Doubles& scratch, Ints& iscratch);
};

struct Intruder {
  double x = 0, y = 0, z = 0;  // x is wrapped into [0, Lx); image counts the wraps
  long long image = 0;
  double vx = 0, vy = 0, vz = 0;
  double fx = 0, fy = 0, fz = 0;
  double diameter = 5.0;
  double mass = 125.0;
};

}  // namespace gd
