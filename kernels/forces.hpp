// kernels/forces.hpp: the intruder's contacts (with the wall and with the grains of its
// list), as the step's passes (step.hpp) and the System use them. The grains' own
// forces are computed in those passes; every force comes from contact.hpp's law.
#pragma once
#include <cstddef>
#include <span>

#include "kernels/aligned.hpp"
#include "kernels/contact.hpp"
#include "kernels/friction.hpp"
#include "kernels/geometry.hpp"
#include "kernels/particles.hpp"

namespace gd {

// The smooth cylindrical wall's force on the intruder, added to in.f (an infinite-mass
// partner at radius R, contact.hpp: wall_contact).
void wall_force_intruder(const ContactLaw& law, const Cylinder& cyl, Intruder& in);

// The intruder's contact forces on the grains of its list: entry k is the force f on the
// intruder from grain near[k] (the grain gets -f), computed where the grain's chunk is in
// a pass and summed after it in list order.
struct IntruderPush {
  Doubles fx, fy, fz;
  Doubles tx, ty, tz;  // with friction: the torque on the intruder from each contact
  // A uniform force on every grain, added with the pushes: the reaction of the
  // momentum-conserving drive (EngineParams::counterforce) along x plus gravity (a grain's
  // weight), 0 otherwise.
  double body_fx = 0.0, body_fy = 0.0, body_fz = 0.0;
};
// Room for the pushes of m grains (and their torques with `spin`).
void size_push(IntruderPush& push, std::size_t m, bool spin = false);
// The contact of the intruder (side i) with one grain (q: the grain's x y z vx vy vz; w:
// its spin, or null without friction): what frictional_contact() reads.
ContactPair intruder_grain_pair(const Cylinder& cyl, const Intruder& in, const double* q,
                                const double* w);
// The pushes summed in list order, added to in.f (and their torques to in.t).
void add_push_to_intruder(const IntruderPush& push, Intruder& in);

}  // namespace gd
