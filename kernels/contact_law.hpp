// kernels/contact_law.hpp: the constants of the contact law (docs/MODEL.md), plain data.
// No defaults here: those of a run are the config's (src/config/keys.cpp), the one place
// they are written; a law built by hand names every constant it needs.
#pragma once

namespace gd {

struct ContactLaw {
  double k = 0.0;     // normal spring
  double zeta = 0.0;  // normal dashpot (a constant, not scaled by the reduced mass)
  // Coulomb friction (friction.hpp): the tangential spring kt and dashpot gamma_t of a
  // contact's sliding history, capped at mu |f_n|. mu = 0 is the frictionless law.
  double mu = 0.0;
  double kt = 0.0;
  double gamma_t = 0.0;
  bool frictional() const { return mu > 0.0; }
};

}  // namespace gd
