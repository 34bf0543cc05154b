#include "forces.hpp"

#include "pair_kernel.hpp"
#include "stored_step.hpp"

#include <omp.h>

#include <array>
#include <cmath>

namespace gd {

namespace {
constexpr double kGrainContact = 1.0;  // d_ij of two grains of diameter 1

// What the pair law reads of two grains, as plain pointers for the inner loops.
struct PairReader {
  const double *x, *y, *z, *vx, *vy, *vz;
  explicit PairReader(const Grains& g)
      : x(g.x.data()), y(g.y.data()), z(g.z.data()),
        vx(g.vx.data()), vy(g.vy.data()), vz(g.vz.data()) {}
  // f_ij = s r_ij; returns s and r_ij = (dx, dy, dz), minimum image in x.
  double scale(const ContactLaw& law, const Cylinder& cyl, int i, int j, double& dx, double& dy,
               double& dz) const {
    dx = cyl.min_image(x[i] - x[j]);
    dy = y[i] - y[j];
    dz = z[i] - z[j];
    return contact_scale(law, kGrainContact, dx, dy, dz, vx[i] - vx[j], vy[i] - vy[j],
                         vz[i] - vz[j]);
  }
};
}  // namespace

void pair_forces_full(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                      PairForces& pf, Grains& g) {
  pack_state(g, pf.packed);
  GrainShares shares = equal_shares(int(g.size()));
  IntruderPush none;
  forces_stored(law, cyl, nl, {}, {}, none, false, 0.0, shares, pf, g);
}

void pair_forces_half(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                      ThreadForces& buf, Grains& g) {
  const int n = int(g.size());
  const int nt = omp_get_max_threads();
  buf.fx.resize(nt);
  buf.fy.resize(nt);
  buf.fz.resize(nt);
  const int* __restrict start = nl.start().data();
  const int* __restrict idx = nl.index().data();
  const PairReader pr(g);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    buf.fx[t].assign(n, 0.0);
    buf.fy[t].assign(n, 0.0);
    buf.fz[t].assign(n, 0.0);
    double* __restrict bx = buf.fx[t].data();
    double* __restrict by = buf.fy[t].data();
    double* __restrict bz = buf.fz[t].data();
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      double sx = 0, sy = 0, sz = 0;
      // The j of one row are distinct, so the scattered updates of one row never collide.
#pragma omp simd reduction(+ : sx, sy, sz)
      for (int p = start[i]; p < start[i + 1]; ++p) {
        const int j = idx[p];
        double dx, dy, dz;
        const double s = pr.scale(law, cyl, i, j, dx, dy, dz);
        sx += s * dx;
        sy += s * dy;
        sz += s * dz;
        bx[j] -= s * dx;
        by[j] -= s * dy;
        bz[j] -= s * dz;
      }
      bx[i] += sx;
      by[i] += sy;
      bz[i] += sz;
    }
    // implicit barrier: every buffer is complete before the reduction reads it
    double* __restrict fx = g.fx.data();
    double* __restrict fy = g.fy.data();
    double* __restrict fz = g.fz.data();
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      double sx = 0, sy = 0, sz = 0;
      for (int u = 0; u < nt; ++u) {
        sx += buf.fx[u][i];
        sy += buf.fy[u][i];
        sz += buf.fz[u][i];
      }
      fx[i] = sx;
      fy[i] = sy;
      fz[i] = sz;
    }
  }
}

void pair_forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                        PairForces& pf, Grains& g) {
  pack_state(g, pf.packed);
  GrainShares shares = equal_shares(int(g.size()));
  IntruderPush none;
  forces_stored(law, cyl, nl, {}, {}, none, false, 0.0, shares, pf, g);
}

void pair_forces(ForceStrategy s, const ContactLaw& law, const Cylinder& cyl,
                 const NeighborList& nl, ForceWorkspace& ws, Grains& g) {
  switch (s) {
    case ForceStrategy::FullList: pair_forces_full(law, cyl, nl, ws.pairs, g); return;
    case ForceStrategy::HalfListBuffers: pair_forces_half(law, cyl, nl, ws.threads, g); return;
    case ForceStrategy::HalfListStored: pair_forces_stored(law, cyl, nl, ws.pairs, g); return;
  }
}


void wall_forces(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                 Grains& g) {
  const int m = int(near.size());
  const int* __restrict list = near.data();
  const double* __restrict y = g.y.data();
  const double* __restrict z = g.z.data();
  const double* __restrict vy = g.vy.data();
  const double* __restrict vz = g.vz.data();
  double* __restrict fy = g.fy.data();
  double* __restrict fz = g.fz.data();
#pragma omp parallel for simd schedule(static)
  for (int p = 0; p < m; ++p) {
    const int j = list[p];
    wall_contact(law, cyl.radius, 0.5, y[j], z[j], vy[j], vz[j], fy[j], fz[j]);
  }
}

void wall_force_intruder(const ContactLaw& law, const Cylinder& cyl, Intruder& in) {
  wall_contact(law, cyl.radius, 0.5 * in.diameter, in.y, in.z, in.vy, in.vz, in.fy, in.fz);
}

void intruder_grain_force(const ContactLaw& law, const Cylinder& cyl, const Intruder& in,
                          const double* q, double& fx, double& fy, double& fz) {
  const double dij = 0.5 * (in.diameter + 1.0);
  const double dx = cyl.min_image(in.x - q[0]), dy = in.y - q[1], dz = in.z - q[2];
  const double s = contact_scale(law, dij, dx, dy, dz, in.vx - q[3], in.vy - q[4], in.vz - q[5]);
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

namespace {
// The loop of intruder_push() over grain states read by `grain(j)` (x y z vx vy vz).
template <class State>
void push_from(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
               State grain, Intruder& in, IntruderPush& push) {
  const std::size_t m = near.size();
  size_push(push, m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::array<double, 6> q = grain(near[k]);
    intruder_grain_force(law, cyl, in, q.data(), push.fx[k], push.fy[k], push.fz[k]);
  }
  add_push_to_intruder(push, in);
}
}  // namespace

void intruder_push(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                   const Grains& g, Intruder& in, IntruderPush& push) {
  push_from(law, cyl, near, [&](int j) {
    return std::array<double, 6>{g.x[j], g.y[j], g.z[j], g.vx[j], g.vy[j], g.vz[j]};
  }, in, push);
}

void intruder_push(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                   const Doubles& packed, Intruder& in, IntruderPush& push) {
  push_from(law, cyl, near, [&](int j) {
    const double* r = packed.data() + std::size_t(kPackedWidth) * j;
    return std::array<double, 6>{r[0], r[1], r[2], r[4], r[5], r[6]};
  }, in, push);
}

void intruder_forces(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                     Grains& g, Intruder& in, IntruderPush& push) {
  intruder_push(law, cyl, near, g, in, push);
  for (std::size_t k = 0; k < near.size(); ++k) {
    const int j = near[k];
    g.fx[j] -= push.fx[k];
    g.fy[j] -= push.fy[k];
    g.fz[j] -= push.fz[k];
  }
  if (push.body_fx != 0.0)
    for (std::size_t i = 0; i < g.size(); ++i) g.fx[i] += push.body_fx;
}

}  // namespace gd
