// kernels/geometry.hpp: the simulation domain, a cylinder of radius R whose axis is x,
// periodic along x with period Lx. Owns the minimum-image convention.
#pragma once
#include <cmath>

#include "kernels/lanes.hpp"

namespace gd {

// Plain data without defaults (the config's, src/config/keys.cpp, are the run's).
struct Cylinder {
  double radius = 0.0;
  double length = 0.0;

  // Minimum image of an axial separation. rint is symmetric (rint(-u) == -rint(u)),
  // so the image of -dx is exactly the negated image of dx: pair forces stay exactly
  // antisymmetric, which the momentum test relies on.
  // One lane or several (lanes.hpp), by the same operations.
  template <class L>
  L min_image(L dx) const {
    using namespace lanes;
    return fnmadd(splat(length, dx), round_to_int(mul(dx, splat(1.0 / length, dx))), dx);
  }

  // Wrap an axial coordinate into [0, Lx).
  double wrap(double x) const {
    double w = x - length * std::floor(x / length);
    return w >= length ? w - length : w;
  }
};

// Squared length, in one lane or several (lanes.hpp); the one expression of every
// displacement and distance test, so that each compiles to the same operations (the list
// rebuilds depend on its last bit).
template <class L>
inline L squared(L dx, L dy, L dz) {
  using namespace lanes;
  return fmadd(dz, dz, fmadd(dy, dy, mul(dx, dx)));
}

}  // namespace gd
