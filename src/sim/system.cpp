#include "system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "integrate.hpp"
#include "team.hpp"
#include "pair_kernel.hpp"
#include "state_hash.hpp"
#include "two_step.hpp"

#include <omp.h>

namespace gd {

namespace {
constexpr double kGrainDiameter = 1.0;
// The strategies whose step runs as the two passes of kernels/stored_step.hpp.
bool fused_step(ForceStrategy s) {
  return s == ForceStrategy::HalfListStored || s == ForceStrategy::FullList;
}
constexpr std::pair<ForceStrategy, const char*> kStrategyNames[] = {
    {ForceStrategy::FullList, "full"},
    {ForceStrategy::HalfListBuffers, "half-buffers"},
    {ForceStrategy::HalfListStored, "half-stored"},
};
}  // namespace

ForceStrategy strategy_from_name(std::string_view name) {
  for (auto [s, n] : kStrategyNames)
    if (name == n) return s;
  throw std::invalid_argument("unknown force strategy '" + std::string(name) +
                              "' (full, half-buffers, half-stored)");
}

const char* strategy_name(ForceStrategy s) {
  for (auto [v, n] : kStrategyNames)
    if (v == s) return n;
  return "?";
}

System::System(const EngineParams& params, Grains grains, Intruder intruder)
    : p_(params),
      g_(std::move(grains)),
      in_(intruder),
      grid_(params.cylinder, kGrainDiameter + params.skin) {
  settle_team();
  check_params();
  set_counterforce();
  rebuild();
  shares_.fit(int(g_.size()));
  compute_forces(false);
}

System::System(const EngineParams& params, const RestartState& r)
    : p_(params),
      g_(r.grains),
      in_(r.intruder),
      grid_(params.cylinder, kGrainDiameter + params.skin) {
  settle_team();
  check_params();
  set_counterforce();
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
  in_ = r.intruder;
  steps_ = r.steps;
  rebuilds_ = r.rebuilds;
  grain_images_ = r.grain_images;
}

RestartState System::restart_state() const {
  return RestartState{g_,     ref_x_,    ref_y_, ref_z_, in_, {ref_in_[0], ref_in_[1], ref_in_[2]},
                      steps_, rebuilds_, grain_images_};
}

void System::check_params() const {
  if (!(p_.skin > 0.0)) throw std::invalid_argument("neighbour skin must be positive");
  if (!(p_.dt > 0.0)) throw std::invalid_argument("time step must be positive");
}

void System::set_counterforce() {
  // The counterforce on the grains rides with the intruder's pushes (add_wall_and_push);
  // F_ex and N are fixed, so it is set once.
  push_.body_fx = p_.counterforce && g_.size() > 0 ? -p_.external_force / double(g_.size()) : 0.0;
}

void System::advance(long steps) {
  settle_team();
  // Fused strategies: pass 1, then (steps - 1) times pass 2 fused with the next pass 1,
  // then pass 2; the full-step velocities exist only at the end, where a caller can read
  // them. Otherwise every step is pass 1 and the separate kernels.
  const bool fused = fused_step(p_.strategy);
  const long stretch = fused ? steps : 1;
  const double h = 0.5 * p_.dt;
  // Steps per sweep and stores chosen by their measured speed (sweep_choice.hpp) unless fixed.
  const bool full = p_.strategy == ForceStrategy::FullList;
  if (full) sweep_choice_.offer(sweep_variants());
  const bool choose = full && sweep_choice_.choices() > 1;
  shares_.fit(int(g_.size()));
  for (long done = 0; done < steps; done += stretch) {
    const double worst2 = kick_drift(g_, h, p_.dt, ref_x_, ref_y_, ref_z_, shares_,
                                     fused ? &workspace_.pairs.packed : nullptr);
    if (!p_.hold_intruder) kick_drift(in_, h, p_.dt);
    if (needs_rebuild(worst2)) rebuild();
    bool stale = false;  // the grain arrays' x and v lag the packed state
    for (long s = 1; s < stretch;) {
      // The steps up to the next rebuild on held threads (team.hpp): no fork and join
      // per pass. A rebuild runs parallel regions of its own, so it ends the hold.
      bool expired = false;
      workspace_.pairs.team.hold(shares_.threads(), [&] {
        while (s < stretch && !expired) {
          double w2 = 0.0;
          const double t0 = choose ? omp_get_wtime() : 0.0;
          const SweepVariant how = full ? sweep_choice_.current() : SweepVariant{};
          const long taken = inner_steps(stretch - s, how, w2);
          if (choose) sweep_choice_.record(taken, omp_get_wtime() - t0);
          s += taken;
          if (how.stream) streamed_steps_ += taken;
          expired = needs_rebuild(w2);
        }
      });
      stale = true;
      if (expired) {
        unpack_state(workspace_.pairs.packed, g_);
        stale = false;
        rebuild();
      }
    }
    if (stale) unpack_state(workspace_.pairs.packed, g_);
    compute_forces(fused);  // the fused pass 2 ends with the grains' closing half kick
    if (!fused) kick(g_, h);
    if (!p_.hold_intruder) kick(in_, h);
    ++steps_;
  }
}

std::vector<SweepVariant> System::sweep_variants() {
  std::vector<int> per_sweep{2, 1};
  if (p_.steps_per_sweep != 0) per_sweep = {p_.steps_per_sweep};
  std::vector<bool> stream{false};
  if (p_.stores == EngineParams::Stores::Streamed) stream = {true};
  // Sized once, so that a list growing past the floor mid-run does not restart the timings.
  if (outgrows_caches_ < 0) outgrows_caches_ = memory_bytes() > kStreamFloor;
  if (p_.stores == EngineParams::Stores::Auto && outgrows_caches_) stream = {false, true};
  std::vector<SweepVariant> v;
  for (const bool s : stream)
    for (const int k : per_sweep) v.push_back({k, s});
  return v;
}

long System::inner_steps(long remaining, const SweepVariant& how, double& worst2) {
  const double h = 0.5 * p_.dt;
  const int n = int(g_.size());
  PairForces& pf = workspace_.pairs;
  if (remaining >= 2 && p_.strategy == ForceStrategy::FullList && how.per_sweep == 2) {
    intruder_contacts(pf.packed);  // the intruder's force at t, before it moves
    move_intruder();  // to t + 1: the first step's push is known
    ++steps_;
    double worst1 = 0.0;
    forces_kick_drift_twice(p_.law, p_.cylinder, nl_, wall_near_, intruder_near_, push_, in_, h,
                            p_.dt, ref_x_, ref_y_, ref_z_, n, shares_, pf, worst1, worst2,
                            how.stream);
    shares_.rebalance(nl_.block_start());
    if (needs_rebuild(worst1)) {  // the list expired after the first step: keep only that
      std::swap(pf.packed, pf.next);
      worst2 = worst1;
      ++pairs_cut_short_;
      return 1;
    }
    close_step();
    paired_steps_ += 2;
    return 2;
  }
  // The pushes computed in the pass, by the threads, and summed after it.
  worst2 = forces_kick_drift(p_.law, p_.cylinder, nl_, wall_near_, intruder_near_, push_, &in_, h,
                             p_.dt, ref_x_, ref_y_, ref_z_, n, shares_, pf, how.stream);
  shares_.rebalance(nl_.block_start());
  close_step();
  return 1;
}

void System::close_step() {
  drive_and_wall();
  add_push_to_intruder(push_, in_);
  move_intruder();
  ++steps_;
}

void System::move_intruder() {
  if (p_.hold_intruder) return;
  const double h = 0.5 * p_.dt;
  kick(in_, h);
  kick_drift(in_, h, p_.dt);
}

bool System::needs_rebuild(double worst2) const {
  // A list stays valid while any two particles have together moved less than the skin.
  const double dg = std::sqrt(worst2);
  const double di = std::hypot(in_.x - ref_in_[0], in_.y - ref_in_[1], in_.z - ref_in_[2]);
  return dg + std::max(dg, di) > p_.skin;
}

void System::drive_and_wall() {
  in_.fx = p_.external_force;
  in_.fy = in_.fz = 0.0;
  wall_force_intruder(p_.law, p_.cylinder, in_);
}

void System::intruder_contacts(const Doubles& packed) {
  drive_and_wall();
  intruder_push(p_.law, p_.cylinder, intruder_near_, packed, in_, push_);
}

void System::compute_forces(bool kick_grains) {
  if (fused_step(p_.strategy)) {
    intruder_contacts(workspace_.pairs.packed);
    forces_stored(p_.law, p_.cylinder, nl_, wall_near_, intruder_near_, push_, kick_grains,
                  0.5 * p_.dt, shares_, workspace_.pairs, g_);
    shares_.rebalance(nl_.block_start());
  } else {
    drive_and_wall();
    pair_forces(p_.strategy, p_.law, p_.cylinder, nl_, workspace_, g_);
    wall_forces(p_.law, p_.cylinder, wall_near_, g_);
    intruder_forces(p_.law, p_.cylinder, intruder_near_, g_, in_, push_);
  }
}

void System::rebuild() {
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
  nl_.build(list_kind(p_.strategy), kGrainDiameter + p_.skin, cyl, grid_, cells_, g_);
  build_intruder_list(in_, 0.5 * (in_.diameter + kGrainDiameter) + p_.skin, cyl, g_,
                      intruder_near_);
  build_wall_list(cyl.radius - 0.5 * kGrainDiameter - p_.skin, g_, wall_near_);

  ref_x_ = g_.x;
  ref_y_ = g_.y;
  ref_z_ = g_.z;
  ref_in_[0] = in_.x;
  ref_in_[1] = in_.y;
  ref_in_[2] = in_.z;
  if (fused_step(p_.strategy)) pack_state(g_, workspace_.pairs.packed);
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
  std::size_t b = g_.bytes() + grid_.bytes() + cells_.bytes() + nl_.bytes() + heap_bytes(intruder_near_) +
                  heap_bytes(wall_near_) + heap_bytes(ref_x_) + heap_bytes(ref_y_) +
                  heap_bytes(ref_z_) + heap_bytes(scratch_) + heap_bytes(iscratch_) +
                  heap_bytes(push_.fx) + heap_bytes(push_.fy) + heap_bytes(push_.fz) +
                  heap_bytes(workspace_.pairs.f) + heap_bytes(workspace_.pairs.packed) +
                  heap_bytes(workspace_.pairs.next);
  for (const auto* t : {&workspace_.threads.fx, &workspace_.threads.fy, &workspace_.threads.fz})
    for (const Doubles& d : *t) b += heap_bytes(d);
  return b;
}

std::uint64_t System::hash() const { return state_hash(p_.cylinder, g_, in_); }

}  // namespace gd
