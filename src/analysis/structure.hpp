// src/analysis/structure.hpp: the structure of a packing, from its positions alone (no
// engine): the radial profile of the packing fraction across the cylinder and the
// bond-orientational order that tells an amorphous packing from a crystallising one.
#pragma once
#include <span>
#include <vector>

namespace gd {

// A cylinder periodic along x; `radius` is the surface particles touch.
struct Tube {
  double radius = 0;
  double length = 0;
};

struct RadialProfile {
  std::vector<double> edges;  // bins.size() + 1 radii from the axis to the wall's surface
  std::vector<double> phi;    // grains' volume in the shell / the shell's volume left free
                              // by the intruder (its part of the shell taken off)
  double phi_core = 0;        // the same over rho < radius - core_margin
  double phi_all = 0;         // over the whole cylinder: the nominal phi measured
  double core_radius = 0;
};

// Volume of a sphere of radius a, its centre at distance s from the axis, inside the
// infinite cylinder of radius r about the axis: the disc-disc intersection area of each
// slice, integrated by 24-point Gauss-Legendre on each side of the slice where the disc
// touches the cylinder (to ~1e-9 of the sphere's volume; exact for a whole sphere).
double sphere_in_cylinder(double a, double s, double r);

// Grains of diameter 1 at (y, z); the intruder of diameter d at (iy, iz) (d = 0: none).
// A grain's volume is split exactly between the shells it spans; the outermost shell takes
// what lies beyond the surface (an overlap with the wall).
RadialProfile radial_profile(std::span<const double> y, std::span<const double> z, const Tube& tube,
                             double intruder_diameter, double iy, double iz, double bin_width,
                             double core_margin);

struct BondOrder {
  double q6_global = 0;         // Q6 of all bonds together (0.575 in fcc, ~1/sqrt(bonds) random)
  double q6_mean = 0;           // mean of the grains' own q6 (0.575 fcc, ~0.3-0.4 amorphous)
  double crystal_fraction = 0;  // grains with >= 7 bonds of d6 > 0.7 (ten Wolde, Ruiz-Montero
                                // & Frenkel 1996): ~0 amorphous, ~1 fcc or hcp
  double bonds_per_grain = 0;   // neighbours within the cutoff
};

// Bonds: grain pairs closer than `cutoff` (periodic along x).
BondOrder bond_order(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                     const Tube& tube, double cutoff = 1.4);

}  // namespace gd
