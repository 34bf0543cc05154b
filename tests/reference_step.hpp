// tests/reference_step.hpp: the time step written out plainly, for the tests to hold the
// engine's step against: velocity Verlet (LAMMPS's fix nve order, the dashpot seeing the
// half-step velocities), the forces from the O(N^2) loops of reference.hpp, the grains
// in id order, no lists, no packing, no threads, no periodic wrap (the reference loops
// take the minimum image of every separation).
#pragma once
#include "io/pack_file.hpp"
#include "reference.hpp"

namespace gd::test {

struct ReferenceState {
  Grains g;  // id order
  Intruder in;
  ReferenceForces f;
};

// The state of `s` in id order, with the forces of that state as the engine starts from
// them (reference_forces() of the positions and the velocities as they are).
inline ReferenceState reference_start(const System& s) {
  ReferenceState r;
  r.g = in_id_order(s.grains());
  r.in = s.intruder();
  r.f = reference_forces(s.params(), r.g, r.in);
  return r;
}

inline void reference_step(const EngineParams& p, ReferenceState& r) {
  const double h = 0.5 * p.dt;
  Grains& g = r.g;
  Intruder& in = r.in;
  const bool move = !p.hold_intruder;
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.vx[k] += h * r.f.fx[k], g.vy[k] += h * r.f.fy[k], g.vz[k] += h * r.f.fz[k];
    g.x[k] += p.dt * g.vx[k], g.y[k] += p.dt * g.vy[k], g.z[k] += p.dt * g.vz[k];
  }
  if (move) {
    in.vx += h * r.f.ix / in.mass, in.vy += h * r.f.iy / in.mass, in.vz += h * r.f.iz / in.mass;
    in.x += p.dt * in.vx, in.y += p.dt * in.vy, in.z += p.dt * in.vz;
  }
  r.f = reference_forces(p, g, in);
  for (std::size_t k = 0; k < g.size(); ++k)
    g.vx[k] += h * r.f.fx[k], g.vy[k] += h * r.f.fy[k], g.vz[k] += h * r.f.fz[k];
  if (move) in.vx += h * r.f.ix / in.mass, in.vy += h * r.f.iy / in.mass, in.vz += h * r.f.iz / in.mass;
}

}  // namespace gd::test
