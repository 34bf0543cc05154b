#include "cli/packing_structure.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "io/pack_file.hpp"
#include "analysis/structure.hpp"

namespace gd {

int packing_structure_command(const std::string& pack_file, double bin_width, double core_margin, bool json) {
  const Packing p = read_packing(pack_file);
  const Tube tube{p.cylinder.radius, p.cylinder.length};
  const Grains& g = p.grains;
  const RadialProfile prof = radial_profile(g.y, g.z, tube, p.intruder.diameter, p.intruder.y, p.intruder.z,
                                            bin_width, core_margin);
  const BondOrder order = bond_order(g.x, g.y, g.z, tube);
  if (json) {
    nlohmann::ordered_json j;
    j["file"] = pack_file;
    j["N"] = g.size();
    j["phi"] = p.phi;
    j["wall_surface_radius"] = p.cylinder.radius;
    j["length"] = p.cylinder.length;
    j["intruder_diameter"] = p.intruder.diameter;
    j["phi_measured"] = prof.phi_all;
    j["phi_core"] = prof.phi_core;
    j["core_radius"] = prof.core_radius;
    j["contact_number"] = p.report.mean_contacts;
    j["energy_per_grain"] = p.report.energy_per_grain;
    j["converged"] = p.report.converged;
    j["q6_global"] = order.q6_global;
    j["q6_mean"] = order.q6_mean;
    j["crystal_fraction"] = order.crystal_fraction;
    j["bonds_per_grain"] = order.bonds_per_grain;
    j["profile"] = {{"rho_lo", std::vector<double>(prof.edges.begin(), prof.edges.end() - 1)},
                    {"rho_hi", std::vector<double>(prof.edges.begin() + 1, prof.edges.end())},
                    {"phi", prof.phi}};
    fmt::print("{}\n", j.dump(2));
    return 0;
  }
  fmt::print("packing {}: N {}, nominal phi {}, wall surface at {} (length {}), intruder D {}\n", pack_file,
             g.size(), p.phi, p.cylinder.radius, p.cylinder.length, p.intruder.diameter);
  fmt::print("phi over the cylinder {:.5f}, over the core (rho < {:.2f}) {:.5f}\n", prof.phi_all,
             prof.core_radius, prof.phi_core);
  fmt::print("contact number z {:.3f}, energy per grain {:.3e}{}\n", p.report.mean_contacts,
             p.report.energy_per_grain, p.report.converged ? "" : " (FIRE not converged)");
  fmt::print("bond order (bonds < 1.4): Q6 {:.4f}, mean q6 {:.4f}, crystal-like grains {:.4f}, {:.2f} bonds "
             "per grain\n", order.q6_global, order.q6_mean, order.crystal_fraction, order.bonds_per_grain);
  fmt::print("{:>8} {:>8} {:>8}\n", "rho_lo", "rho_hi", "phi");
  for (std::size_t k = 0; k < prof.phi.size(); ++k)
    fmt::print("{:8.3f} {:8.3f} {:8.4f}\n", prof.edges[k], prof.edges[k + 1], prof.phi[k]);
  return 0;
}

}  // namespace gd
