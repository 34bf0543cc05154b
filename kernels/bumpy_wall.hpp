// kernels/bumpy_wall.hpp: the bumpy wall (system.wall = "bumpy"): the cylinder's surface
// lined with fixed grains, so that the wall takes axial momentum and the packing cannot
// slide along it as a whole.
//
// Construction (docs/MODEL.md "Walls"): one layer of grains
// of diameter 1, centres on the cylinder of radius R + 1/2 (their inner surfaces touch the smooth wall's radius
// R), in rings along the axis: an even number of rings, about sqrt(3)/2 apart (the rows of
// a triangular lattice) and exactly Lx / rings apart, so the axis stays periodic; each ring
// holds the most grains whose neighbours are at least a diameter apart along the ring
// (chord), and every other ring is turned by half that spacing. The gaps of this lattice
// hold a grain under loads well below k d (the contacts are soft: under a gravity of 0.05
// k / m a grain was pressed through at the bottom, in LAMMPS as here). The wall grains never move (velocity and angular
// velocity 0) and do not interact with each other; with friction their contacts with the
// grains carry sliding histories like any other.
#pragma once
#include <span>
#include <vector>

#include "kernels/aligned.hpp"
#include "kernels/geometry.hpp"
#include "kernels/particles.hpp"

namespace gd {

struct BumpyWall {
  int rings = 0, per_ring = 0;
  double ring_spacing = 0, centre_radius = 0;
  Doubles x, y, z;  // wall grain w = ring * per_ring + j
  std::size_t size() const { return x.size(); }
};

BumpyWall make_bumpy_wall(const Cylinder& cyl);

// For entry k of a list of grains near the wall, the wall grains closer than a range to
// that grain: index[start[k] .. start[k + 1]), by ring and then along the ring.
struct BumpList {
  std::vector<int> start, index;
};
// The bump list of `near` (grain slots, ascending).
void build_bump_list(const BumpyWall& w, const Cylinder& cyl, const Grains& g,
                     std::span<const int> near, double range, BumpList& out);

}  // namespace gd
