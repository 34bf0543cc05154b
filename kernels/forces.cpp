#include "forces.hpp"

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

void size_push(IntruderPush& push, std::size_t m) {
  push.fx.resize(m);
  push.fy.resize(m);
  push.fz.resize(m);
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
}

}  // namespace gd
