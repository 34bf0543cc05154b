// kernels/friction.hpp: the frictional contact (contact.friction > 0): the normal force of
// contact.hpp (normal_force()) plus a tangential spring and dashpot on the contact's sliding history, capped
// by Coulomb's mu |f_n| (the Cundall-Strack slider), and the torques it exerts. The
// convention is LAMMPS's `pair_style granular ... tangential linear_history kt xgammat mu`
// with `damping velocity` (docs/MODEL.md "Options beyond the paper" gives the equations):
//
//   n = r_ij / r, delta = d_ij - r, v = v_i - v_j,   f_n = k delta - zeta (v . n)
//   v_t = v - (v . n) n - (a_i w_i + a_j w_j) x n           (a: the radii)
//   xi  <- xi projected onto the contact plane, its length kept;  xi += dt v_t
//   f_t = -kt xi - gamma_t v_t; where |f_t| > mu |f_n|: f_t scaled to mu |f_n| and
//         xi = -(f_t + gamma_t v_t) / kt (the spring stretched just to the slip force);
//         a contact without history (xi = 0) then carries no tangential force
//   f_i = f_n n + f_t, tau_i = -(a_i - delta / 2) n x f_t, tau_j = -(a_j - delta / 2) n x f_t
//
// Every operation is odd in (r_ij, v_ij, xi_ij) and even in the swap of (a, w) between the
// two sides, so grain j's row gives exactly -f_i and xi_ji = -xi_ij, to the last bit: each
// grain sums its own row and keeps its own copy of each contact's history (friction.cpp is
// compiled without contraction of multiply-adds, so that no product is fused differently
// on the two sides).
#pragma once
#include "kernels/aligned.hpp"
#include "kernels/contact.hpp"
#include "kernels/geometry.hpp"
#include "kernels/history.hpp"
#include "kernels/particles.hpp"
#include "kernels/rows.hpp"

namespace gd {

// One side of a contact as the frictional law reads it.
struct SpinSide {
  double radius;
  double w[3];  // angular velocity
};
// A side whose spin is read from a row of kSpinWidth (w), or at rest where w is null (a
// wall grain, or any grain without friction).
inline SpinSide spin_side(double radius, const double* w) {
  return w ? SpinSide{radius, {w[0], w[1], w[2]}} : SpinSide{radius, {0.0, 0.0, 0.0}};
}

// The geometry of one contact, side i against side j: the contact distance dij, the
// separation d = r_i - r_j (minimum image) and relative velocity dv = v_i - v_j.
struct ContactPair {
  double dij;
  SpinSide i, j;
  double d[3], dv[3];
};

// How a pass treats the contacts' histories: each is turned into the contact plane and
// advanced by dt where `update` (not in the force evaluation of a starting state; a slip
// resets it either way).
struct HistoryStep {
  bool update;
  double dt;
};

// Where one contact's force and torques are added: f (3 values), and the torques on side
// i and side j (either may be null).
struct ContactSums {
  double* f;
  double* ti;
  double* tj;
};

// The frictional force on i from j and the torques, added to `out`. xi is the contact's
// history as i keeps it. Apart (r >= dij) it is set to 0 and nothing is added. Returns
// whether the pair is in contact.
bool frictional_contact(const ContactLaw& law, const ContactPair& c, double xi[3], HistoryStep step,
                        const ContactSums& out);

// The elastic energy kt |xi|^2 / 2 stored in a history.
inline double tangential_energy(const ContactLaw& law, const double xi[3]) {
  return 0.5 * law.kt * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
}

// The grains' angular velocities as rows of kSpinWidth doubles (wx wy wz 0), 32-byte
// aligned, row n (the list's sentinel) zero: what the frictional rows read.
void pack_spins(const Grains& g, Doubles& rows);
// The spins of the rows back into the grain arrays.
void unpack_spins(const Doubles& rows, Grains& g);

// The frictional rows: the row loop (row_loop.hpp) with the normal and tangential parts.
// The forces and torques of the grains of `range` of rows.packed with rows.spins, to out.
// The entries' histories h.pairs (pair_history_offset()), held how far h.held says, are
// updated.
void friction_rows(const ContactLaw& law, const RowsView& rows, ContactHistory& h, HistoryStep step,
                   GrainRange range, const ChunkForces& out);

}  // namespace gd
