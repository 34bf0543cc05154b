// src/sim/system.hpp: the state of one simulation (grains, intruder, the lists derived
// from them) and its time step. The step reads in data-flow order (ARCHITECTURE.md, "One
// time step"; its equations in docs/MODEL.md); the kernels in kernels/ do the work.
#pragma once
#include <array>
#include <cstdint>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "kernels/bumpy_wall.hpp"
#include "kernels/cell_list.hpp"
#include "kernels/contact.hpp"
#include "sim/engine_params.hpp"
#include "kernels/forces.hpp"
#include "kernels/geometry.hpp"
#include "kernels/grain_shares.hpp"
#include "kernels/history.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/particles.hpp"
#include "sim/restart_state.hpp"
#include "kernels/step.hpp"

namespace gd {

// The force path, as run files record it (/run force_path). One is left: `full`, the
// full neighbour list with each grain summing its own row (bitwise the same at any thread
// count). The half-list paths were retired: 0.70x its speed with AVX-512 lanes, 0.43-0.47x
// with AVX2 lanes (bench/LOG.md, 2026-12-17).
inline constexpr const char* kForcePath = "full";

// Below this size of the arrays a step reads streamed stores are not used: the state
// then stays in the caches of any recent machine, and streaming it to memory cost 11-13%
// (12,478 grains, 3.6 MB); at 99,820 grains (29 MB) they were 5-9% faster on an AVX-512
// machine whose last-level cache is 32 MB per cluster of cores (bench/LOG.md). Only
// AVX-512 builds stream; the others ignore it.
inline constexpr std::size_t kStreamFloor = std::size_t(8) << 20;

class System {
 public:
  System(const EngineParams& params, Grains grains, Intruder intruder);
  // Continue from a restart state; `params` must be those of the run that wrote it.
  System(const EngineParams& params, const RestartState& restart);
  RestartState restart_state() const;

  // `steps` steps; the same trajectory however a run is divided into calls, but a longer
  // call is faster: between its first and last step the grain arrays are not updated
  // (step.hpp: the fused pass), so read the state at the ends of calls.
  void advance(long steps);
  void step() { advance(1); }
  // Multiply all velocities by `factor`.
  void scale_velocities(double factor);
  // Grain velocities v = a v + b f (energy minimisation, src/setup/fire.cpp).
  void mix_grain_velocities(double a, double b);
  // The time step may change between steps (FIRE adapts it).
  void set_dt(double dt);

  const EngineParams& params() const { return p_; }
  const Grains& grains() const { return g_; }
  const Intruder& intruder() const { return in_; }
  // Intruder x without the periodic wrap.
  double intruder_unwrapped_x() const { return in_.x + double(in_.image) * p_.cylinder.length; }
  long steps() const { return steps_; }
  // The periodic wraps of all grains together: sum over grains of (x unwrapped - x) / Lx,
  // counted at each rebuild where x is wrapped. With it, the grains' centre of mass
  // (observables.hpp) is known unwrapped from the state alone.
  std::int64_t grain_images() const { return grain_images_; }
  double time() const { return double(steps_) * p_.dt; }
  long rebuilds() const { return rebuilds_; }
  // Steps whose state went to memory past the caches (EngineParams::stores).
  long streamed_steps() const { return streamed_steps_; }
  std::uint64_t hash() const;
  // Heap bytes of the state and everything derived from it (lists, scratch, workspaces).
  std::size_t memory_bytes() const;

  const NeighborList& neighbors() const { return nl_; }
  // Friction: the contacts' sliding histories (history.hpp) and the lists they sit beside.
  const ContactHistory& history() const { return history_; }
  HistoryLists history_lists() const;
  // The bumpy wall (empty for a smooth one) and its bump list beside wall_near().
  const BumpyWall& bumps() const { return bumps_; }
  std::span<const int> bump_start() const { return bumps_list_.start; }
  std::span<const int> bump_index() const { return bumps_list_.index; }
  std::span<const int> intruder_near() const { return intruder_near_; }
  std::span<const int> wall_near() const { return wall_near_; }

 private:
  StepContext context();
  bool friction() const { return p_.law.frictional(); }
  // The opening half of a step for the grains: v += h f, x += dt v (and w += h t).
  double open_grains();
  // Whether the grains' largest squared displacement worst2 (or the intruder's) since the
  // last build has used up the skin.
  bool needs_rebuild(double worst2) const;
  void rebuild();
  // The grain arrays' positions and velocities from the packed state, if they lag it.
  void sync_grains();
  // The intruder's force: F_ex, the wall, then the grains' pushes of the last pass.
  void intruder_force();
  // The intruder's halves of a step (nothing while it is held).
  void open_intruder();   // v += h f / m0, x += dt v
  void close_intruder();  // v += h f / m0
  // The forces of the packed state, the grains' closing kick with `kick`.
  void compute_forces(bool kick);
  bool stream() const;
  void check_params() const;
  void set_body_force();  // counterforce and gravity as the grains' uniform push

  EngineParams p_;
  Grains g_;
  Intruder in_;
  CellGrid grid_;
  CellList cells_;
  NeighborList nl_;
  StepBuffers buf_;
  IntruderPush push_;
  GrainShares shares_;  // the threads' grains in the passes of a step
  std::vector<int> intruder_near_, wall_near_;
  ContactHistory history_;
  bool update_history_ = true;  // false for the force evaluation of a starting state
  BumpyWall bumps_;
  BumpList bumps_list_;
  Doubles ref_x_, ref_y_, ref_z_;  // positions at the last rebuild
  double ref_in_[3] = {0, 0, 0};
  Doubles scratch_;
  Ints iscratch_;
  bool stale_ = false;  // the grain arrays' x and v lag buf_.packed (and spins buf_.spins)
  long steps_ = 0, rebuilds_ = 0;
  std::int64_t grain_images_ = 0;
  long streamed_steps_ = 0;
  int outgrows_caches_ = -1;  // memory_bytes() > kStreamFloor; -1: not yet known
};

}  // namespace gd
