#include "kernels/step.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "kernels/friction.hpp"
#include "kernels/integrate.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/team.hpp"

namespace gd {

namespace {

// The two contact models a pass runs, chosen once per pass (force_pass()): the same
// geometry (the grains' rows, the wall or its bumps, the intruder), the normal law alone
// or with the tangential part and its histories (friction.hpp).
struct Frictionless {
  static void rows(const StepContext& ctx, const RowsView& rows, GrainRange range,
                   const ChunkForces& out) {
    full_block_forces(ctx.law, rows, range, out);
  }
  // Entry e of the bump list: contact c of a wall grain with the chunk's grain at o.
  static void bump(const StepContext& ctx, const ContactPair& c, int /*e*/, int o,
                   const ChunkForces& out) {
    const double s = contact_scale(ctx.law, c.dij, c.d, c.dv);
    out.fx[o] += s * c.d[0], out.fy[o] += s * c.d[1], out.fz[o] += s * c.d[2];
  }
  // Entry k of the intruder's list: its contact c with the chunk's grain at o; the force on
  // the intruder to push (the grain gets -f, chunk_forces()).
  static void intruder(const StepContext& ctx, const ContactPair& c, int k, int /*o*/,
                       IntruderPush& push, const ChunkForces& /*out*/) {
    const double s = contact_scale(ctx.law, c.dij, c.d, c.dv);
    push.fx[k] = s * c.d[0], push.fy[k] = s * c.d[1], push.fz[k] = s * c.d[2];
  }
};

struct Frictional {
  static HistoryStep step(const StepContext& ctx) { return {ctx.update_history, ctx.dt}; }
  static void rows(const StepContext& ctx, const RowsView& rows, GrainRange range,
                   const ChunkForces& out) {
    friction_rows(ctx.law, rows, *ctx.history, step(ctx), range, out);
  }
  static void bump(const StepContext& ctx, const ContactPair& c, int e, int o,
                   const ChunkForces& out) {
    double f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
    frictional_contact(ctx.law, c, ctx.history->wall.data() + 3 * e, step(ctx), {f, t, nullptr});
    out.fx[o] += f[0], out.fy[o] += f[1], out.fz[o] += f[2];
    out.tx[o] += t[0], out.ty[o] += t[1], out.tz[o] += t[2];
  }
  static void intruder(const StepContext& ctx, const ContactPair& c, int k, int o,
                       IntruderPush& push, const ChunkForces& out) {
    double f[3] = {0, 0, 0}, t_in[3] = {0, 0, 0}, t_g[3] = {0, 0, 0};
    frictional_contact(ctx.law, c, ctx.history->intruder.data() + 3 * k, step(ctx), {f, t_in, t_g});
    push.fx[k] = f[0], push.fy[k] = f[1], push.fz[k] = f[2];
    push.tx[k] = t_in[0], push.ty[k] = t_in[1], push.tz[k] = t_in[2];
    out.tx[o] += t_g[0], out.ty[o] += t_g[1], out.tz[o] += t_g[2];
  }
};

// The spin row of slot i, or null (no friction).
inline const double* spin_of(const RowsView& rows, int i) {
  return rows.spins ? rows.spins + std::size_t(kSpinWidth) * i : nullptr;
}

// The entries of a sorted list of grain slots that lie in a GrainRange: from `begin` while
// *c < last (a second binary search for the end cost more than the walk, bench/LOG.md).
struct ListRange {
  const int *begin, *stop;  // stop: the list's end
  const int* list;          // the list's first entry: *c is entry c - list
  int last;
  bool in(const int* c) const { return c != stop && *c < last; }
};
inline ListRange in_range(std::span<const int> list, GrainRange r) {
  const int* end = list.data() + list.size();
  return {std::lower_bound(list.data(), end, r.first), end, list.data(), r.last};
}

// The smooth wall's contacts of the chunk's grains near it.
void smooth_wall(const StepContext& ctx, const RowsView& rows, GrainRange range,
                 const ChunkForces& out) {
  const ListRange near = in_range(ctx.wall_near, range);
  for (const int* c = near.begin; near.in(c); ++c) {
    const double* a = rows.packed + std::size_t(kPackedWidth) * *c;
    wall_contact(ctx.law, ctx.cyl.radius, kGrainRadius, {a[1], a[2], a[5], a[6]},
                 out.fy[*c - range.first], out.fz[*c - range.first]);
  }
}

// The bumpy wall's contacts of the chunk's grains near it (the wall grains at rest).
template <class Model>
void bumpy_wall(const StepContext& ctx, const RowsView& rows, GrainRange range,
                const ChunkForces& out) {
  const BumpyWall& w = *ctx.bumps;
  const ListRange near = in_range(ctx.wall_near, range);
  for (const int* c = near.begin; near.in(c); ++c) {
    const std::size_t k = std::size_t(c - near.list);
    const double* a = rows.packed + std::size_t(kPackedWidth) * *c;
    const SpinSide grain = spin_side(kGrainRadius, spin_of(rows, *c));
    for (int e = ctx.bump_start[k]; e < ctx.bump_start[k + 1]; ++e) {
      const int b = ctx.bump_index[e];
      const ContactPair pair{kGrainDiameter, grain, spin_side(kGrainRadius, nullptr),
                             {ctx.cyl.min_image(a[0] - w.x[b]), a[1] - w.y[b], a[2] - w.z[b]},
                             {a[4], a[5], a[6]}};
      Model::bump(ctx, pair, e, *c - range.first, out);
    }
  }
}

// The forces on the grains of `range` (first a whole block) of rows.packed, to out: pairs
// (full list), then the wall or its bumps, then the intruder's push (each computed for
// ctx.intruder and kept in push), then the body force (counterforce, gravity).
template <class Model>
void chunk_forces(const StepContext& ctx, const RowsView& rows, IntruderPush& push,
                  GrainRange range, const ChunkForces& out) {
  Model::rows(ctx, rows, range, out);
  if (ctx.bumps)
    bumpy_wall<Model>(ctx, rows, range, out);
  else
    smooth_wall(ctx, rows, range, out);
  const ListRange near = in_range(ctx.intruder_near, range);
  for (const int* c = near.begin; near.in(c); ++c) {
    const int k = int(c - near.list);
    const double* a = rows.packed + std::size_t(kPackedWidth) * *c;
    const double q[6] = {a[0], a[1], a[2], a[4], a[5], a[6]};
    const int o = *c - range.first;
    Model::intruder(ctx, intruder_grain_pair(ctx.cyl, ctx.intruder, q, spin_of(rows, *c)), k, o, push, out);
    out.fx[o] -= push.fx[k];
    out.fy[o] -= push.fy[k];
    out.fz[o] -= push.fz[k];
  }
  // 0: no loop, so the default keeps its bits.
  const double body[3] = {push.body_fx, push.body_fy, push.body_fz};
  double* sums[3] = {out.fx, out.fy, out.fz};
  for (int c = 0; c < 3; ++c)
    if (body[c] != 0.0)
      for (int i = range.first; i < range.last; ++i) sums[c][i - range.first] += body[c];
}

// The force part of both passes: for each thread's share of the grains, chunk by chunk,
// the forces of rows.packed go to buffers and finish(range, forces) takes the chunk's
// grains (fx[i - first] for grain i; the torques with friction) and returns a squared
// displacement; the largest is returned. Times each thread's share for the rebalancing.
template <class Model, class Finish>
double model_pass(const StepContext& ctx, const RowsView& rows, IntruderPush& push,
                  GrainShares& shares, Finish finish) {
  const int nt = shares.threads();
  ThreadMax worst(nt);
  run_team(nt, [&](int t) {
    const double t0 = omp_get_wtime();
    const int lo = shares.lo(t), hi = shares.hi(t);
    alignas(64) double bx[kChunk], by[kChunk], bz[kChunk], tx[kChunk], ty[kChunk], tz[kChunk];
    const ChunkForces out{bx, by, bz, tx, ty, tz};
    for (int first = lo; first < hi; first += kChunk) {  // lo is a whole block
      const GrainRange range{first, std::min(first + kChunk, hi)};
      // Each grain sums its own row: no pair forces to share, no barrier.
      chunk_forces<Model>(ctx, rows, push, range, out);
      worst[t] = std::max(worst[t], finish(range, out));
    }
    shares.record(t, omp_get_wtime() - t0);
  });
  return worst.value();
}

// model_pass() for the model of ctx.law, the rows of buf.packed (and its spins with friction).
template <class Finish>
double force_pass(const StepContext& ctx, IntruderPush& push, int n, GrainShares& shares,
                  const StepBuffers& buf, Finish finish) {
  const bool spin = ctx.law.frictional();
  const RowsView rows{buf.packed.data(), spin ? buf.spins.data() : nullptr,
                      ctx.nl.block_start().data(), ctx.nl.block_index().data(), n,
                      prefetch_ahead(ctx.nl.reach()), ctx.cyl};
  size_push(push, ctx.intruder_near.size(), spin);
  return spin ? model_pass<Frictional>(ctx, rows, push, shares, finish)
              : model_pass<Frictionless>(ctx, rows, push, shares, finish);
}

}  // namespace

void close_pass(const StepContext& ctx, IntruderPush& push, bool kick, GrainShares& shares,
                StepBuffers& buf, Grains& g) {
  const double h = 0.5 * ctx.dt;
  const bool spin = ctx.law.frictional();
  if (spin) pack_spins(g, buf.spins);
  force_pass(ctx, push, int(g.size()), shares, buf, [&](GrainRange r, const ChunkForces& f) {
    for (int i = r.first; i < r.last; ++i) {
      g.fx[i] = f.fx[i - r.first];
      g.fy[i] = f.fy[i - r.first];
      g.fz[i] = f.fz[i - r.first];
    }
    for (int i = r.first; kick && i < r.last; ++i) {
      g.vx[i] += h * f.fx[i - r.first];
      g.vy[i] += h * f.fy[i - r.first];
      g.vz[i] += h * f.fz[i - r.first];
    }
    for (int i = r.first; spin && i < r.last; ++i) {
      g.tx[i] = f.tx[i - r.first];
      g.ty[i] = f.ty[i - r.first];
      g.tz[i] = f.tz[i - r.first];
    }
    return 0.0;
  });
  // The spins are kicked after the pass: its contacts read the neighbours' spins.
  if (spin && kick) kick_spins(g, h, shares);
}

double close_open_pass(const StepContext& ctx, IntruderPush& push, int n, GrainShares& shares,
                       StepBuffers& buf, bool stream) {
  size_packed(buf.next, n);
  const double h = 0.5 * ctx.dt;
  const bool spin = ctx.law.frictional();
  if (spin) {
    if (buf.spins.size() != std::size_t(kSpinWidth) * (n + 1))
      throw std::logic_error("close_open_pass: the spin rows are not packed");
    buf.spins_next.resize(buf.spins.size());
    for (int c = 0; c < kSpinWidth; ++c) buf.spins_next[std::size_t(kSpinWidth) * n + c] = 0.0;
  }
  const double a = h / sphere_inertia(1.0, kGrainDiameter);  // as kick_spins()
  const double* w_cur = buf.spins.data();
  double* w_out = buf.spins_next.data();
  const DriftRows drift{buf.packed.data(), buf.next.data(), ctx.rx.data(), ctx.ry.data(),
                        ctx.rz.data(), h, ctx.dt, stream};
  const double worst = force_pass(ctx, push, n, shares, buf, [&](GrainRange r, const ChunkForces& f) {
    for (int i = r.first; spin && i < r.last; ++i) {
      const double* w = w_cur + std::size_t(kSpinWidth) * i;
      double* o = w_out + std::size_t(kSpinWidth) * i;
      const int k = i - r.first;
      double wx = w[0], wy = w[1], wz = w[2];
      wx += a * f.tx[k], wy += a * f.ty[k], wz += a * f.tz[k];
      wx += a * f.tx[k], wy += a * f.ty[k], wz += a * f.tz[k];
      o[0] = wx, o[1] = wy, o[2] = wz, o[3] = 0.0;
    }
    return kick_kick_drift_rows(drift, f, r);
  });
  std::swap(buf.packed, buf.next);
  if (spin) std::swap(buf.spins, buf.spins_next);
  return worst;
}

}  // namespace gd
