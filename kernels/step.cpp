#include "step.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "friction.hpp"
#include "integrate.hpp"
#include "pair_kernel.hpp"
#include "team.hpp"

namespace gd {

namespace {
// The bumpy wall's contacts of the chunk's grains near it (the wall grains at rest).
void bump_forces(const StepContext& ctx, const double* state, int first, int last, double* bx,
                 double* by, double* bz, double* tx, double* ty, double* tz) {
  const BumpyWall& w = *ctx.bumps;
  const int* near = ctx.wall_near.data();
  const int* end = near + ctx.wall_near.size();
  for (const int* c = std::lower_bound(near, end, first); c != end && *c < last; ++c) {
    const std::size_t k = std::size_t(c - near);
    const double* a = state + std::size_t(kPackedWidth) * *c;
    const int o = *c - first;
    for (int e = ctx.bump_start[k]; e < ctx.bump_start[k + 1]; ++e) {
      const int b = ctx.bump_index[e];
      const double d[3] = {ctx.cyl.min_image(a[0] - w.x[b]), a[1] - w.y[b], a[2] - w.z[b]};
      if (ctx.law.frictional()) {
        const double* spin = ctx.spin_rows + std::size_t(kSpinWidth) * *c;
        const SpinSide me{kGrainRadius, {spin[0], spin[1], spin[2]}}, wall{kGrainRadius, {0, 0, 0}};
        double f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
        const double dv[3] = {a[4], a[5], a[6]};
        frictional_contact(ctx.law, kGrainDiameter, me, wall, d, dv, ctx.history->wall.data() + 3 * e,
                           ctx.update_history, ctx.dt, f, t, nullptr);
        bx[o] += f[0], by[o] += f[1], bz[o] += f[2];
        tx[o] += t[0], ty[o] += t[1], tz[o] += t[2];
      } else {
        const double s = contact_scale(ctx.law, kGrainDiameter, d[0], d[1], d[2], a[4], a[5], a[6]);
        bx[o] += s * d[0], by[o] += s * d[1], bz[o] += s * d[2];
      }
    }
  }
}
}  // namespace

void chunk_forces(const StepContext& ctx, const double* state, int n, int ahead,
                  IntruderPush& push, int first, int last, double* bx, double* by, double* bz,
                  double* tx, double* ty, double* tz) {
  const NeighborList& nl = ctx.nl;
  if (ctx.law.frictional()) {
    friction_rows(ctx.law, ctx.cyl, state, ctx.spin_rows, nl.block_start().data(),
                  nl.block_index().data(), n, first, last,
                  ctx.history->pairs.data(), ctx.history->held.data(), ctx.update_history, ctx.dt,
                  bx, by, bz, tx, ty, tz);
  } else {
    full_block_forces(ctx.law, ctx.cyl, state, nl.block_start().data(), nl.block_index().data(), n,
                      first / kGrainBlock, (last + kGrainBlock - 1) / kGrainBlock, ahead, bx, by, bz);
  }
  if (ctx.bumps) {
    bump_forces(ctx, state, first, last, bx, by, bz, tx, ty, tz);
  } else {
    const int* w_end = ctx.wall_near.data() + ctx.wall_near.size();
    for (const int* w = std::lower_bound(ctx.wall_near.data(), w_end, first); w != w_end && *w < last; ++w) {
      const double* a = state + std::size_t(kPackedWidth) * *w;
      wall_contact(ctx.law, ctx.cyl.radius, kGrainRadius, a[1], a[2], a[5], a[6], by[*w - first],
                   bz[*w - first]);
    }
  }
  const int* c0 = ctx.intruder_near.data();
  const int* c_end = c0 + ctx.intruder_near.size();
  for (const int* c = std::lower_bound(c0, c_end, first); c != c_end && *c < last; ++c) {
    const std::size_t k = std::size_t(c - c0);
    const double* a = state + std::size_t(kPackedWidth) * *c;
    const double q[6] = {a[0], a[1], a[2], a[4], a[5], a[6]};
    const int o = *c - first;
    if (ctx.law.frictional()) {
      const double* w = ctx.spin_rows + std::size_t(kSpinWidth) * *c;
      double f[3], t_in[3], t_g[3];
      intruder_grain_friction(ctx.law, ctx.cyl, ctx.intruder, q, w, ctx.history->intruder.data() + 3 * k,
                              ctx.update_history, ctx.dt, f, t_in, t_g);
      push.fx[k] = f[0], push.fy[k] = f[1], push.fz[k] = f[2];
      push.tx[k] = t_in[0], push.ty[k] = t_in[1], push.tz[k] = t_in[2];
      tx[o] += t_g[0], ty[o] += t_g[1], tz[o] += t_g[2];
    } else {
      intruder_grain_force(ctx.law, ctx.cyl, ctx.intruder, q, push.fx[k], push.fy[k], push.fz[k]);
    }
    bx[o] -= push.fx[k];
    by[o] -= push.fy[k];
    bz[o] -= push.fz[k];
  }
  // 0: no loop, so the default keeps its bits.
  const double body[3] = {push.body_fx, push.body_fy, push.body_fz};
  double* sums[3] = {bx, by, bz};
  for (int c = 0; c < 3; ++c)
    if (body[c] != 0.0)
      for (int i = first; i < last; ++i) sums[c][i - first] += body[c];
}

namespace {
// The force part of both passes: for each thread's share of the grains, chunk by chunk,
// the forces of buf.packed go to buffers and finish(first, last, fx, fy, fz, tx, ty, tz)
// takes the chunk's grains [first, last) (fx[i - first] for grain i; the torques with
// friction) and returns a squared displacement; the largest is returned. Times each thread's share for the rebalancing.
template <class Finish>
double force_pass(const StepContext& ctx, IntruderPush& push, int n, GrainShares& shares,
                  const StepBuffers& buf, Finish finish) {
  const double* packed = buf.packed.data();
  const int ahead = prefetch_ahead(ctx.nl.reach());
  size_push(push, ctx.intruder_near.size(), ctx.law.frictional());
  const int nt = shares.threads();
  ThreadMax worst(nt);
  run_team(nt, [&](int t) {
    const double t0 = omp_get_wtime();
    const int lo = shares.lo(t), hi = shares.hi(t);
    alignas(64) double bx[kChunk], by[kChunk], bz[kChunk], tx[kChunk], ty[kChunk], tz[kChunk];
    for (int first = lo; first < hi; first += kChunk) {  // lo is a whole block
      const int last = std::min(first + kChunk, hi);
      // Each grain sums its own row: no pair forces to share, no barrier.
      chunk_forces(ctx, packed, n, ahead, push, first, last, bx, by, bz, tx, ty, tz);
      worst[t] = std::max(worst[t], finish(first, last, bx, by, bz, tx, ty, tz));
    }
    shares.record(t, omp_get_wtime() - t0);
  });
  return worst.value();
}
}  // namespace

void close_pass(const StepContext& ctx, IntruderPush& push, bool kick, GrainShares& shares,
                StepBuffers& buf, Grains& g) {
  const double h = 0.5 * ctx.dt;
  const bool spin = ctx.law.frictional();
  StepContext with_rows = ctx;
  if (spin) {
    pack_spins(g, buf.spins);
    with_rows.spin_rows = buf.spins.data();
  }
  force_pass(with_rows, push, int(g.size()), shares, buf,
             [&](int first, int last, const double* fx, const double* fy, const double* fz,
                 const double* tx, const double* ty, const double* tz) {
               for (int i = first; i < last; ++i) {
                 g.fx[i] = fx[i - first];
                 g.fy[i] = fy[i - first];
                 g.fz[i] = fz[i - first];
               }
               for (int i = first; kick && i < last; ++i) {
                 g.vx[i] += h * fx[i - first];
                 g.vy[i] += h * fy[i - first];
                 g.vz[i] += h * fz[i - first];
               }
               for (int i = first; spin && i < last; ++i) {
                 g.tx[i] = tx[i - first];
                 g.ty[i] = ty[i - first];
                 g.tz[i] = tz[i - first];
               }
               return 0.0;
             });
  // The spins are kicked after the pass: its contacts read the neighbours' spins.
  if (spin && kick) kick_spins(g, h, shares);
}

double close_open_pass(const StepContext& ctx, IntruderPush& push, int n, GrainShares& shares,
                       StepBuffers& buf, bool stream) {
  size_packed(buf.next, n);
  const double* cur = buf.packed.data();
  double* out = buf.next.data();
  const double h = 0.5 * ctx.dt;
  const bool spin = ctx.law.frictional();
  StepContext with_rows = ctx;
  if (spin) {
    if (buf.spins.size() != std::size_t(kSpinWidth) * (n + 1))
      throw std::logic_error("close_open_pass: the spin rows are not packed");
    buf.spins_next.resize(buf.spins.size());
    for (int c = 0; c < kSpinWidth; ++c) buf.spins_next[std::size_t(kSpinWidth) * n + c] = 0.0;
    with_rows.spin_rows = buf.spins.data();
  }
  const double a = h / sphere_inertia(1.0, kGrainDiameter);  // as kick_spins()
  const double* w_cur = buf.spins.data();
  double* w_out = buf.spins_next.data();
  const double worst = force_pass(
      with_rows, push, n, shares, buf,
      [&](int first, int last, const double* fx, const double* fy, const double* fz,
          const double* tx, const double* ty, const double* tz) {
        for (int i = first; spin && i < last; ++i) {
          const double* w = w_cur + std::size_t(kSpinWidth) * i;
          double* o = w_out + std::size_t(kSpinWidth) * i;
          const int k = i - first;
          double wx = w[0], wy = w[1], wz = w[2];
          wx += a * tx[k], wy += a * ty[k], wz += a * tz[k];
          wx += a * tx[k], wy += a * ty[k], wz += a * tz[k];
          o[0] = wx, o[1] = wy, o[2] = wz, o[3] = 0.0;
        }
        return kick_kick_drift_rows(cur, fx, fy, fz, first, last, h, ctx.dt, ctx.rx.data(),
                                    ctx.ry.data(), ctx.rz.data(), out, stream);
      });
  std::swap(buf.packed, buf.next);
  if (spin) std::swap(buf.spins, buf.spins_next);
  return worst;
}

}  // namespace gd
