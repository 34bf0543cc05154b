// kernels/particles.hpp: the structure-of-arrays store of the grains (all of diameter 1,
// mass 1) and the intruder, a single large particle kept apart from the grain arrays.
// Grains carry a stable id (1..N; the intruder is id 0) so output can be written in
// id order whatever the memory order is.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/aligned.hpp"

namespace gd {

struct Grains {
  Doubles x, y, z, vx, vy, vz, fx, fy, fz;
  Ints id;
  // Angular velocity and torque, for frictional contacts only (contact.friction > 0):
  // with `spin` false they stay empty and a frictionless run carries no rotation.
  bool spin = false;
  Doubles wx, wy, wz, tx, ty, tz;

  std::size_t size() const { return x.size(); }
  std::size_t bytes() const;  // heap bytes of all arrays
  void resize(std::size_t n);
  // Sizes (true) or frees (false) the spin arrays; new entries are 0.
  void set_spin(bool on);
  // Reorder every array so that new slot s holds the grain that was at old slot order[s].
  // scratch is reused between calls to avoid allocation at rebuilds.
  void permute(std::span<const int> order, Doubles& scratch, Ints& iscratch);
};

struct Intruder {
  double x = 0, y = 0, z = 0;  // x is wrapped into [0, Lx); image counts the wraps
  long long image = 0;
  double vx = 0, vy = 0, vz = 0;
  double fx = 0, fy = 0, fz = 0;
  double diameter = 0.0;  // set by whoever places it (random_placement: D, mass D^3)
  double mass = 0.0;
  // Rotation, used only with friction: angular velocity and torque (a solid sphere).
  double wx = 0, wy = 0, wz = 0;
  double tx = 0, ty = 0, tz = 0;
};

// Moment of inertia of a solid sphere of mass m and diameter d: m d^2 / 10.
inline double sphere_inertia(double mass, double diameter) {
  return 0.1 * mass * diameter * diameter;
}

}  // namespace gd
