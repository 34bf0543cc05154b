// src/sim/models.hpp: the closed-form results of docs/MODEL.md: the damped-oscillator contact
// of two bodies of reduced mass mu, and the two drag laws the paper compares with.
#pragma once
#include "kernels/contact.hpp"

namespace gd {

// Contact duration pi / sqrt(w0^2 - g^2), w0 = sqrt(k / mu), g = zeta / (2 mu);
// infinite when the pair is overdamped (it never separates at delta = 0).
double contact_time(const ContactLaw& law, double mu);
// Restitution exp(-g t_c); 0 when overdamped.
double restitution(const ContactLaw& law, double mu);

// For an intruder of diameter D (mass D^3) among unit grains, m_r = D^3 / (D^3 + 1):
// collision model F = (1 + e) m_r (D + 1)^2 phi V^2,
// linear law      F = zeta / (1 - e) m_r (D + 1)^2 phi V.
// The paper's e is that of a grain pair (mu = 1/2: 0.80 at zeta = 0.1, its Fig. 7
// caption); the intruder-grain pair's e (mu = m_r: 0.85 for D = 5) is a labelled variant.
struct DragModels {
  double restitution, collision, linear;                       // grain-pair e (the paper's)
  double restitution_intruder, collision_intruder, linear_intruder;  // intruder-grain e
};
DragModels drag_models(const ContactLaw& law, double intruder_diameter, double phi, double V);

}  // namespace gd
