#include "sim/system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "kernels/friction.hpp"
#include "kernels/integrate.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/state_hash.hpp"
#include "kernels/team.hpp"

namespace gd {

System::System(const EngineParams& params, Grains grains, Intruder intruder)
    : p_(params),
      g_(std::move(grains)),
      in_(intruder),
      grid_(params.cylinder, kGrainDiameter + params.skin) {
  settle_team();
  check_params();
  set_body_force();
  if (friction()) g_.set_spin(true);
  if (p_.wall == EngineParams::Wall::Bumpy) bumps_ = make_bumpy_wall(p_.cylinder);
  rebuild();
  shares_.fit(int(g_.size()));
  // The forces of the starting state: its histories are those it was given, not advanced.
  update_history_ = false;
  compute_forces(false);
  update_history_ = true;
}

System::System(const EngineParams& params, const RestartState& r)
    : p_(params),
      g_(r.grains),
      in_(r.intruder),
      grid_(params.cylinder, kGrainDiameter + params.skin) {
  settle_team();
  check_params();
  set_body_force();
  if (friction() && !(r.grains.spin && r.grains.wx.size() == r.grains.size()))
    throw std::invalid_argument("restart state: friction is on but the state has no spins");
  if (friction()) g_.set_spin(true);
  if (p_.wall == EngineParams::Wall::Bumpy) bumps_ = make_bumpy_wall(p_.cylinder);
  const std::size_t n = g_.size();
  if (r.ref_x.size() != n || r.ref_y.size() != n || r.ref_z.size() != n)
    throw std::invalid_argument("restart state: reference positions do not match the grains");
  // Rebuild the lists from the positions they were built from: those are already in
  // cell order, so the sort keeps them in place and the lists come out as they were.
  g_.x = r.ref_x;
  g_.y = r.ref_y;
  g_.z = r.ref_z;
  in_.x = r.ref_intruder[0];
  in_.y = r.ref_intruder[1];
  in_.z = r.ref_intruder[2];
  rebuild();
  if (g_.id != r.grains.id)
    throw std::invalid_argument("restart state: reference positions are not in cell order");
  g_ = r.grains;
  if (!friction()) g_.set_spin(false);
  in_ = r.intruder;
  if (friction()) from_records(r.history, history_lists(), history_);
  steps_ = r.steps;
  rebuilds_ = r.rebuilds;
  grain_images_ = r.grain_images;
}

RestartState System::restart_state() const {
  RestartState r{g_,     ref_x_,    ref_y_, ref_z_, in_, {ref_in_[0], ref_in_[1], ref_in_[2]},
                 steps_, rebuilds_, grain_images_, {}};
  if (friction()) r.history = to_records(history_, history_lists());
  return r;
}

HistoryLists System::history_lists() const {
  return HistoryLists{nl_, intruder_near_, wall_near_, bumps_list_.start, bumps_list_.index, g_.id};
}

void System::check_params() const {
  if (!(p_.skin > 0.0)) throw std::invalid_argument("neighbour skin must be positive");
  if (!(p_.dt > 0.0)) throw std::invalid_argument("time step must be positive");
  if (!(p_.law.k > 0.0)) throw std::invalid_argument("contact spring k must be positive");
  if (!(p_.cylinder.radius > 0.0 && p_.cylinder.length > 0.0))
    throw std::invalid_argument("the cylinder needs a positive radius and length");
  if (!(in_.diameter > 0.0 && in_.mass > 0.0))
    throw std::invalid_argument("the intruder needs a positive diameter and mass");
  if (p_.law.frictional() && !(p_.law.kt > 0.0))
    throw std::invalid_argument("friction needs a positive tangential spring kt");
}

void System::set_body_force() {
  // The counterforce and gravity on the grains ride with the intruder's pushes (step.cpp);
  // F_ex, g and N are fixed, so they are set once. Each term is 0 when off, so the sums
  // keep the bits of a run without them.
  push_.body_fx = p_.counterforce && g_.size() > 0 ? -p_.external_force / double(g_.size()) : 0.0;
  push_.body_fx += p_.gravity[0];
  push_.body_fy = p_.gravity[1];
  push_.body_fz = p_.gravity[2];
}

// Velocity Verlet, in data-flow order. The grains' closing kick of one step and the
// opening kick and drift of the next run as one fused pass (step.hpp), so the opening
// pass runs once per call and the grain arrays are brought up to date at its end.
void System::advance(long steps) {
  if (steps <= 0) return;
  settle_team();
  shares_.fit(int(g_.size()));
  // Sized once, so that a list growing past the floor mid-run does not switch the stores.
  if (outgrows_caches_ < 0) outgrows_caches_ = memory_bytes() > kStreamFloor;
  // Opening half of the first step: v += h f, x += dt v (grains into the packed state too).
  double worst2 = open_grains();
  if (friction()) pack_spins(g_, buf_.spins);
  open_intruder();
  for (long s = 1;; ++s) {
    if (needs_rebuild(worst2)) rebuild();
    if (s == steps) break;
    // Forces (and torques) at t + dt, the closing kicks, and the next step's opening
    // kicks and drift, in one pass from the packed state (and spin rows) to the next.
    worst2 = close_open_pass(context(), push_, int(g_.size()), shares_, buf_, stream());
    stale_ = true;
    if (stream()) ++streamed_steps_;
    shares_.rebalance(nl_.block_start());
    intruder_force();
    close_intruder();
    open_intruder();
    ++steps_;
  }
  // The last step's forces and closing kick, into the grain arrays.
  sync_grains();
  compute_forces(true);
  close_intruder();
  ++steps_;
}

double System::open_grains() {
  const double h = 0.5 * p_.dt;
  const double worst2 = kick_drift(g_, h, p_.dt, {ref_x_, ref_y_, ref_z_}, shares_, &buf_.packed);
  if (friction()) kick_spins(g_, h, shares_);
  return worst2;
}

StepContext System::context() {
  StepContext c{p_.law, p_.cylinder, nl_,    wall_near_, intruder_near_,
                ref_x_, ref_y_,      ref_z_, in_,        p_.dt};
  if (friction()) {
    c.history = &history_;
    c.update_history = update_history_;
  }
  if (p_.wall == EngineParams::Wall::Bumpy) {
    c.bumps = &bumps_;
    c.bump_start = bumps_list_.start;
    c.bump_index = bumps_list_.index;
  }
  return c;
}

void System::compute_forces(bool kick) {
  close_pass(context(), push_, kick, shares_, buf_, g_);
  shares_.rebalance(nl_.block_start());
  intruder_force();
}

void System::intruder_force() {
  in_.fx = p_.external_force + in_.mass * p_.gravity[0];
  in_.fy = in_.mass * p_.gravity[1];
  in_.fz = in_.mass * p_.gravity[2];
  wall_force_intruder(p_.law, p_.cylinder, in_);
  add_push_to_intruder(push_, in_);
}

void System::open_intruder() {
  if (!p_.hold_intruder) kick_drift(in_, 0.5 * p_.dt, p_.dt, friction());
}

void System::close_intruder() {
  if (!p_.hold_intruder) kick(in_, 0.5 * p_.dt, friction());
}

bool System::stream() const {
  if (p_.stores != EngineParams::Stores::Auto) return p_.stores == EngineParams::Stores::Streamed;
  return outgrows_caches_ > 0;
}

bool System::needs_rebuild(double worst2) const {
  // A list stays valid while any two particles have together moved less than the skin.
  const double dg = std::sqrt(worst2);
  const double di = std::hypot(in_.x - ref_in_[0], in_.y - ref_in_[1], in_.z - ref_in_[2]);
  return dg + std::max(dg, di) > p_.skin;
}

void System::sync_grains() {
  if (stale_) {
    unpack_state(buf_.packed, g_);
    if (friction()) unpack_spins(buf_.spins, g_);
  }
  stale_ = false;
}

void System::rebuild() {
  sync_grains();
  // The histories by ids before the slots and lists change; beside the new lists after.
  HistoryRecords carried;
  if (friction()) carried = to_records(history_, history_lists());
  const Cylinder& cyl = p_.cylinder;
  const int n = int(g_.size());
  std::int64_t wraps = 0;  // an integer sum: exact at any thread count
#pragma omp parallel for schedule(static) reduction(+ : wraps)
  for (int i = 0; i < n; ++i) {
    const double w = cyl.wrap(g_.x[i]);
    wraps += std::llround((g_.x[i] - w) / cyl.length);
    g_.x[i] = w;
  }
  grain_images_ += wraps;
  const double w = cyl.wrap(in_.x);
  in_.image += std::llround((in_.x - w) / cyl.length);
  in_.x = w;

  cells_.build(grid_, g_);
  g_.permute(cells_.order(), scratch_, iscratch_);
  // Rebuilds are rare: the permutation's scratch is freed rather than kept.
  Doubles().swap(scratch_);
  Ints().swap(iscratch_);
  nl_.build(kGrainDiameter + p_.skin, cyl, grid_, cells_, g_, friction());
  build_intruder_list(in_, intruder_contact_distance(in_.diameter) + p_.skin, cyl, g_,
                      intruder_near_);
  build_wall_list(cyl.radius - kGrainRadius - p_.skin, g_, wall_near_);
  if (p_.wall == EngineParams::Wall::Bumpy)
    build_bump_list(bumps_, cyl, g_, wall_near_, kGrainDiameter + p_.skin, bumps_list_);
  if (friction()) from_records(carried, history_lists(), history_);

  ref_x_ = g_.x;
  ref_y_ = g_.y;
  ref_z_ = g_.z;
  ref_in_[0] = in_.x;
  ref_in_[1] = in_.y;
  ref_in_[2] = in_.z;
  pack_state(g_, buf_.packed);
  if (friction()) pack_spins(g_, buf_.spins);
  ++rebuilds_;
}

void System::scale_velocities(double factor) {
  const int n = int(g_.size());
#pragma omp parallel for simd schedule(static)
  for (int i = 0; i < n; ++i) {
    g_.vx[i] *= factor;
    g_.vy[i] *= factor;
    g_.vz[i] *= factor;
  }
  in_.vx *= factor;
  in_.vy *= factor;
  in_.vz *= factor;
}

void System::mix_grain_velocities(double a, double b) { mix_velocities(g_, a, b); }

void System::set_dt(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("time step must be positive");
  p_.dt = dt;
}

std::size_t System::memory_bytes() const {
  return g_.bytes() + grid_.bytes() + cells_.bytes() + nl_.bytes() + heap_bytes(intruder_near_) +
         heap_bytes(wall_near_) + heap_bytes(ref_x_) + heap_bytes(ref_y_) + heap_bytes(ref_z_) +
         heap_bytes(scratch_) + heap_bytes(iscratch_) + heap_bytes(push_.fx) +
         heap_bytes(push_.fy) + heap_bytes(push_.fz) + heap_bytes(buf_.packed) +
         heap_bytes(buf_.next) + history_.bytes() + heap_bytes(bumps_.x) * 3 +
         heap_bytes(bumps_list_.start) + heap_bytes(bumps_list_.index);
}

std::uint64_t System::hash() const {
  if (!friction()) return state_hash(p_.cylinder, g_, in_);
  return state_hash(p_.cylinder, g_, in_, to_records(history_, history_lists()));
}

}  // namespace gd
