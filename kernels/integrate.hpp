// kernels/integrate.hpp: velocity Verlet for the grains (mass 1) and the intruder.
// Forces are evaluated with the half-step velocities, as LAMMPS's fix nve does, so the
// dashpot sees v(t + dt/2).
#pragma once
#include "kernels/aligned.hpp"
#include "kernels/grain_shares.hpp"
#include "kernels/particles.hpp"

namespace gd {

// Positions to measure displacements from (those of the last list build).
struct Positions {
  const Doubles &x, &y, &z;
};

// v += h f; x += dt v. Returns the largest squared displacement from `ref`. With `packed`,
// also writes the packed state of pair_kernel.hpp (the opening pass of the step,
// step.hpp). Threads take the grains of `shares`.
double kick_drift(Grains& g, double h, double dt, const Positions& ref, const GrainShares& shares,
                  Doubles* packed = nullptr);
// v = a v + b f (the FIRE mixing step), a pass over the grains.
void mix_velocities(Grains& g, double a, double b);

// w += h t / I for every grain (friction: the spin arrays), I = sphere_inertia(1, 1).
void kick_spins(Grains& g, double h, const GrainShares& shares);

// The intruder's halves; with `spin` also w += h t / I.
void kick_drift(Intruder& in, double h, double dt, bool spin = false);
void kick(Intruder& in, double h, bool spin = false);

}  // namespace gd
