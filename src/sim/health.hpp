// src/sim/health.hpp: numerical faults that must stop a run before they reach a
// checkpoint: a non-finite position, velocity or force; a grain whose centre is beyond
// the wall (docs/MODEL.md, "Walls": the wall pushes back at any depth, so this is a
// fault); an overlap larger than a set fraction of the grain diameter (a dt too large for
// the forces).
#pragma once
#include <array>
#include <string>

#include "sim/system.hpp"

namespace gd {

// "" when healthy, else a diagnostic naming the step, the particle ids and the values.
std::string health_fault(const System& s, double overlap_limit);

// The energy balance of a run from a reference state on. The dashpots only dissipate and
// the wall is at rest, so the energy E = kinetic + elastic can grow by no more than the
// work of the drive, W = F_ex (x(t) - x(t0)) along the axis (less F_ex times the grains'
// centre-of-mass travel with drive.counterforce). Velocity Verlet adds a bounded
// error of order (omega dt)^2 / 8 of the elastic energy, under 0.3% for the dt the config
// allows (a contact lasts at least 20 steps); a dt too large for the forces makes E grow
// without bound. So a growth beyond W by more than kSlack of (|E(t0)| + |W|) is a fault.
class EnergyBalance {
 public:
  static constexpr double kSlack = 0.05;
  explicit EnergyBalance(const System& s);
  // "" when the balance holds, else a diagnostic with the step and the energies.
  std::string check(const System& s) const;

 private:
  // The drive's work since the reference state (F_ex, the counterforce and gravity).
  double drive_work(const System& s) const;
  double e0_;
  std::array<double, 3> in0_, com0_;  // intruder (x unwrapped) and grains' centre
};

}  // namespace gd
