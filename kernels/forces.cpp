#include "forces.hpp"

#include "friction.hpp"

namespace gd {

void wall_force_intruder(const ContactLaw& law, const Cylinder& cyl, Intruder& in) {
  wall_contact(law, cyl.radius, 0.5 * in.diameter, in.y, in.z, in.vy, in.vz, in.fy, in.fz);
}

void intruder_grain_force(const ContactLaw& law, const Cylinder& cyl, const Intruder& in,
                          const double* q, double& fx, double& fy, double& fz) {
  const double dx = cyl.min_image(in.x - q[0]), dy = in.y - q[1], dz = in.z - q[2];
  const double s = contact_scale(law, intruder_contact_distance(in.diameter), dx, dy, dz,
                                 in.vx - q[3], in.vy - q[4], in.vz - q[5]);
  fx = s * dx;
  fy = s * dy;
  fz = s * dz;
}

void intruder_grain_friction(const ContactLaw& law, const Cylinder& cyl, const Intruder& in,
                             const double* q, const double* w, double* xi, bool update, double dt,
                             double f[3], double t_in[3], double t_grain[3]) {
  const double d[3] = {cyl.min_image(in.x - q[0]), in.y - q[1], in.z - q[2]};
  const double dv[3] = {in.vx - q[3], in.vy - q[4], in.vz - q[5]};
  const SpinSide a{0.5 * in.diameter, {in.wx, in.wy, in.wz}}, b{kGrainRadius, {w[0], w[1], w[2]}};
  for (int c = 0; c < 3; ++c) f[c] = t_in[c] = t_grain[c] = 0.0;
  frictional_contact(law, intruder_contact_distance(in.diameter), a, b, d, dv, xi, update, dt, f,
                     t_in, t_grain);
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
