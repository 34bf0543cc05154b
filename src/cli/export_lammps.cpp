#include "export_lammps.hpp"

#include <fmt/core.h>

#include "lammps_data.hpp"
#include "pack_file.hpp"

namespace gd {

int export_lammps_command(const std::string& pack_h5, const std::string& out, bool force) {
  const Packing p = read_packing(pack_h5);
  write_lammps_data(out, p, force ? Overwrite::Allow : Overwrite::Refuse);
  fmt::print("wrote {}: {} grains (type 1, ids 1..{}) and the intruder (type 2, id {}, D = {}, m0 = {}); "
             "box x 0..{} (periodic), y and z -{}..{}\n",
             out, p.grains.size(), p.grains.size(), p.grains.size() + 1, p.intruder.diameter, p.intruder.mass,
             p.cylinder.length, p.cylinder.radius, p.cylinder.radius);
  return 0;
}

}  // namespace gd
