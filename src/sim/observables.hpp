// src/sim/observables.hpp: quantities measured on a System: energies, momentum, contact
// counts and the intruder's contact force F_c = sum k delta cos(theta) (docs/MODEL.md).
// Sums are taken in a fixed order (kernels/reduce.hpp).
#pragma once
#include <array>
#include <vector>

#include "sim/system.hpp"

namespace gd {

// With friction, `rotational` is the spins' kinetic energy and `tangential` the elastic
// energy of the contacts' tangential springs (kt |xi|^2 / 2 per contact); 0 otherwise.
// With the bumpy wall, `wall` is that of its grains' contacts.
struct Energies {
  double kinetic = 0, pair = 0, wall = 0, intruder = 0;
  double rotational = 0, tangential = 0;
  double potential() const { return pair + wall + intruder + tangential; }
  double total() const { return kinetic + rotational + potential(); }
};

struct IntruderContacts {
  int count = 0;
  double fc = 0;  // sum over contacts of k delta n_x, n from the intruder to the grain
};

Energies energies(const System& s);
std::array<double, 3> momentum(const System& s);
// The grains' centre of mass, x unwrapped (System::grain_images()), and their mean
// velocity: the packing's frame, in which the drag's V is measured (docs/MODEL.md,
// "What is measured, and in which frame").
struct CentreOfMass {
  std::array<double, 3> position{}, velocity{};
};
CentreOfMass grains_centre_of_mass(const System& s);
int grain_contacts(const System& s);  // grain-grain pairs in contact
IntruderContacts intruder_contacts(const System& s);
int wall_contacts(const System& s);      // grains touching the cylinder wall
// Every contact (grain-grain, grain-intruder) as (id_i < id_j, k delta), the intruder's
// id 0, sorted by ids so the list does not depend on memory order. For force chains.
struct NormalForce {
  int i = 0, j = 0;
  double force = 0;
};
std::vector<NormalForce> contact_network(const System& s);
double max_overlap(const System& s);      // largest grain-grain, grain-intruder or grain-wall overlap
double max_grain_force(const System& s);  // largest |f| on a grain

}  // namespace gd
