// kernels/geometry.hpp: the simulation domain, a cylinder of radius R whose axis is x,
// periodic along x with period Lx. Owns the minimum-image convention.
#pragma once
#include <cmath>

namespace gd {

struct Cylinder {
  double radius = 7.5;
  double length = 60.0;

  // Minimum image of an axial separation. rint is symmetric (rint(-u) == -rint(u)),
  // so the image of -dx is exactly the negated image of dx: pair forces stay exactly
  // antisymmetric, which the momentum test relies on.
  double min_image(double dx) const { return dx - length * std::rint(dx * (1.0 / length)); }

  // Wrap an axial coordinate into [0, Lx).
  double wrap(double x) const {
    double w = x - length * std::floor(x / length);
    return w >= length ? w - length : w;
  }
};

// Squared length; the one expression of every displacement test, so that each compiles
// to the same operations (the list rebuilds depend on its last bit).
// With FMA the fused form is spelled out: contraction may fuse either product first, and
// the vector kernels must match the scalar loops bit for bit.
inline double squared(double dx, double dy, double dz) {
#if defined(__FMA__)
  return std::fma(dz, dz, std::fma(dy, dy, dx * dx));
#else
  return dx * dx + dy * dy + dz * dz;
#endif
}

}  // namespace gd
