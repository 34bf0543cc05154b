#include "sim/models.hpp"

#include <cmath>
#include <limits>

namespace gd {

namespace {
double damped_frequency2(const ContactLaw& law, double mu) {
  const double g = law.zeta / (2.0 * mu);
  return law.k / mu - g * g;
}
}  // namespace

double contact_time(const ContactLaw& law, double mu) {
  const double w2 = damped_frequency2(law, mu);
  return w2 > 0 ? M_PI / std::sqrt(w2) : std::numeric_limits<double>::infinity();
}

double restitution(const ContactLaw& law, double mu) {
  const double w2 = damped_frequency2(law, mu);
  return w2 > 0 ? std::exp(-law.zeta / (2.0 * mu) * M_PI / std::sqrt(w2)) : 0.0;
}

DragModels drag_models(const ContactLaw& law, double intruder_diameter, double phi, double V) {
  const double m0 = intruder_diameter * intruder_diameter * intruder_diameter;
  const double mr = m0 / (m0 + 1.0);
  const double area = (intruder_diameter + 1.0) * (intruder_diameter + 1.0);
  auto collision = [&](double e) { return (1.0 + e) * mr * area * phi * V * V; };
  auto linear = [&](double e) { return law.zeta / (1.0 - e) * mr * area * phi * V; };
  const double e = restitution(law, 0.5), ei = restitution(law, mr);
  return {e, collision(e), linear(e), ei, collision(ei), linear(ei)};
}

}  // namespace gd
