#include "cli/export_lammps.hpp"

#include <fmt/core.h>

#include <optional>

#include "kernels/bumpy_wall.hpp"
#include "config/config.hpp"
#include "io/lammps_data.hpp"
#include "io/pack_file.hpp"

namespace gd {

int export_lammps_command(const std::string& pack_h5, const std::string& out, bool force) {
  const Packing p = read_packing(pack_h5);
  // The wall is the one the packing was made against (its stored config); an imported
  // packing has none, and the smooth wall needs no atoms.
  std::optional<BumpyWall> wall;
  if (!p.config_toml.empty() &&
      parse_stored_config(p.config_toml, pack_h5 + ":/parameters/config").system.wall == "bumpy")
    wall = make_bumpy_wall(p.cylinder);
  write_lammps_data(out, p, force ? Overwrite::Allow : Overwrite::Refuse, wall ? &*wall : nullptr);
  const double half = wall ? 2 * p.cylinder.radius : p.cylinder.radius;  // lammps_data.hpp
  fmt::print("wrote {}: {} grains (type 1, ids 1..{}) and the intruder (type 2, id {}, D = {}, m0 = {}); "
             "box x 0..{} (periodic), y and z -{}..{}\n",
             out, p.grains.size(), p.grains.size(), p.grains.size() + 1, p.intruder.diameter, p.intruder.mass,
             p.cylinder.length, half, half);
  if (wall)
    fmt::print("  and the bumpy wall: {} grains (type 3, ids {}..{}, at rest), {} rings of {} on radius {}\n",
               wall->size(), p.grains.size() + 2, p.grains.size() + 1 + wall->size(), wall->rings, wall->per_ring,
               wall->centre_radius);
  return 0;
}

}  // namespace gd
