// kernels/state_hash.hpp: a 64-bit hash of the dynamical state (positions with x wrapped
// into [0, Lx), velocities; with friction also the spins and
// contact histories), intruder first, then grains in id order. Two states with
// the same hash are, for all practical purposes, bit-identical.
#pragma once
#include <cstdint>
#include <string>

#include "kernels/geometry.hpp"
#include "kernels/hash_hex.hpp"
#include "kernels/history_records.hpp"
#include "kernels/particles.hpp"

namespace gd {

std::uint64_t state_hash(const Cylinder& cyl, const Grains& g, const Intruder& in);
// With friction: the same, then the angular velocities (intruder, grains in id order) and
// the contacts' histories (history_records.hpp's order).
std::uint64_t state_hash(const Cylinder& cyl, const Grains& g, const Intruder& in,
                         const HistoryRecords& history);

}  // namespace gd
