// src/sim/health.hpp: numerical faults that must stop a run before they reach a
// checkpoint: a non-finite position, velocity or force; a grain whose centre is beyond
// the wall (SPEC.md: the wall pushes back at any depth, so this is a fault); an overlap
// larger than a set fraction of the grain diameter (a dt too large for the forces).
#pragma once
#include <string>

#include "system.hpp"

namespace gd {

// "" when healthy, else a diagnostic naming the step, the particle ids and the values.
std::string health_fault(const System& s, double overlap_limit);

}  // namespace gd
