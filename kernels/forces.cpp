#include "kernels/forces.hpp"

namespace gd {

void wall_force_intruder(const ContactLaw& law, const Cylinder& cyl, Intruder& in) {
  wall_contact(law, cyl.radius, 0.5 * in.diameter, {in.y, in.z, in.vy, in.vz}, in.fy, in.fz);
}

ContactPair intruder_grain_pair(const Cylinder& cyl, const Intruder& in, const double* q,
                                const double* w) {
  return {intruder_contact_distance(in.diameter),
          {0.5 * in.diameter, {in.wx, in.wy, in.wz}},
          spin_side(kGrainRadius, w),
          {cyl.min_image(in.x - q[0]), in.y - q[1], in.z - q[2]},
          {in.vx - q[3], in.vy - q[4], in.vz - q[5]}};
}

void size_push(IntruderPush& push, std::size_t m, bool spin) {
  push.fx.resize(m);
  push.fy.resize(m);
  push.fz.resize(m);
  for (Doubles* t : {&push.tx, &push.ty, &push.tz}) t->resize(spin ? m : 0);
}

void add_push_to_intruder(const IntruderPush& push, Intruder& in) {
  double sx = 0, sy = 0, sz = 0;
  for (std::size_t k = 0; k < push.fx.size(); ++k) {
    sx += push.fx[k];
    sy += push.fy[k];
    sz += push.fz[k];
  }
  in.fx += sx;
  in.fy += sy;
  in.fz += sz;
  double tx = 0, ty = 0, tz = 0;
  for (std::size_t k = 0; k < push.tx.size(); ++k) {
    tx += push.tx[k];
    ty += push.ty[k];
    tz += push.tz[k];
  }
  in.tx = tx;
  in.ty = ty;
  in.tz = tz;
}

}  // namespace gd
