#include "io/pack_file.hpp"

#include <vector>

#include "io/h5.hpp"

namespace gd {

Grains in_id_order(const Grains& g) {
  const std::size_t n = g.size();
  std::vector<int> order(n, -1);
  for (std::size_t s = 0; s < n; ++s) {
    const int id = g.id[s];
    if (id < 1 || std::size_t(id) > n || order[std::size_t(id - 1)] >= 0)
      throw std::invalid_argument("grain ids are not a permutation of 1..N");
    order[std::size_t(id - 1)] = int(s);
  }
  Grains out = g;
  Doubles scratch;
  Ints iscratch;
  out.permute(order, scratch, iscratch);
  return out;
}

std::vector<double> interleave(const Doubles& a, const Doubles& b, const Doubles& c) {
  std::vector<double> v(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) v[3 * i] = a[i], v[3 * i + 1] = b[i], v[3 * i + 2] = c[i];
  return v;
}

void write_packing(const std::string& path, const Packing& p, const Provenance& prov,
                   Overwrite policy) {
  AtomicFile out(path, policy);
  {
    h5::Handle f = h5::create_file(out.temp_path());
    h5::Handle h5md = h5::create_group(f, "h5md");
    h5::set_attr(h5md, "version", std::string("1.1"));
    h5::set_attr(h5md, "creator", std::string("granudrag ") + prov.version);

    const Grains g = in_id_order(p.grains);
    const hsize_t n = g.size();
    h5::Handle grains = h5::create_group(f, "particles/grains");
    h5::write(grains, "position", interleave(g.x, g.y, g.z).data(), {n, 3});
    h5::write(grains, "id", std::vector<std::int32_t>(g.id.begin(), g.id.end()));
    h5::set_attr(grains, "diameter", 1.0);
    h5::set_attr(grains, "mass", 1.0);
    h5::Handle in = h5::create_group(f, "particles/intruder");
    const double ip[3] = {p.intruder.x, p.intruder.y, p.intruder.z};
    h5::write(in, "position", ip, {3}, false);
    h5::set_attr(in, "diameter", p.intruder.diameter);
    h5::set_attr(in, "mass", p.intruder.mass);

    h5::Handle pk = h5::create_group(f, "packing");
    h5::set_attr(pk, "radius", p.cylinder.radius);
    h5::set_attr(pk, "length", p.cylinder.length);
    h5::set_attr(pk, "intruder_diameter", p.intruder.diameter);
    h5::set_attr(pk, "phi", p.phi);
    h5::set_attr(pk, "N", std::int64_t(n));
    h5::set_attr(pk, "seed", std::int64_t(p.seed));
    h5::set_attr(pk, "tolerance", p.tolerance);
    h5::set_attr(pk, "iterations", std::int64_t(p.report.iterations));
    h5::set_attr(pk, "list_builds", std::int64_t(p.report.rebuilds));
    h5::set_attr(pk, "converged", std::int64_t(p.report.converged));
    h5::set_attr(pk, "max_force", p.report.max_force);
    h5::set_attr(pk, "max_overlap", p.report.max_overlap);
    h5::set_attr(pk, "mean_contacts", p.report.mean_contacts);
    h5::set_attr(pk, "energy_per_grain", p.report.energy_per_grain);
    h5::write_string(f, "parameters/config", p.config_toml);
    write_provenance(f, prov);
    h5::flush(f);
  }
  out.commit();
}

Packing read_packing(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  if (!h5::exists(f, "packing") || !h5::exists(f, "particles/grains/position"))
    throw h5::IoError(path + ": not a granudrag packing file (no /packing group)");
  Packing p;
  p.source = path;
  h5::Handle pk = h5::open_group(f, "packing");
  p.cylinder.radius = h5::attr_double(pk, "radius");
  p.cylinder.length = h5::attr_double(pk, "length");
  p.phi = h5::attr_double(pk, "phi");
  p.seed = long(h5::attr_int(pk, "seed"));
  p.tolerance = h5::attr_double(pk, "tolerance");
  p.report.iterations = long(h5::attr_int(pk, "iterations"));
  if (h5::has_attr(pk, "list_builds")) p.report.rebuilds = long(h5::attr_int(pk, "list_builds"));
  p.report.converged = h5::attr_int(pk, "converged") != 0;
  p.report.max_force = h5::attr_double(pk, "max_force");
  p.report.max_overlap = h5::attr_double(pk, "max_overlap");
  p.report.mean_contacts = h5::attr_double(pk, "mean_contacts");
  p.report.energy_per_grain = h5::attr_double(pk, "energy_per_grain");

  std::vector<hsize_t> dims;
  const std::vector<double> pos = h5::read<double>(f, "particles/grains/position", &dims);
  if (dims.size() != 2 || dims[1] != 3)
    throw h5::IoError(path + ": /particles/grains/position is not an N x 3 array");
  const std::vector<std::int32_t> id = h5::read<std::int32_t>(f, "particles/grains/id");
  const std::size_t n = dims[0];
  if (id.size() != n) throw h5::IoError(path + ": /particles/grains/id does not match the positions");
  p.grains.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.grains.x[i] = pos[3 * i];
    p.grains.y[i] = pos[3 * i + 1];
    p.grains.z[i] = pos[3 * i + 2];
    p.grains.id[i] = id[i];
  }
  const std::vector<double> ip = h5::read<double>(f, "particles/intruder/position");
  if (ip.size() != 3) throw h5::IoError(path + ": /particles/intruder/position is not 3 numbers");
  h5::Handle in = h5::open_group(f, "particles/intruder");
  p.intruder.x = ip[0], p.intruder.y = ip[1], p.intruder.z = ip[2];
  p.intruder.diameter = h5::attr_double(in, "diameter");
  p.intruder.mass = h5::attr_double(in, "mass");
  if (h5::exists(f, "parameters/config")) p.config_toml = h5::read_string(f, "parameters/config");
  try {
    (void)in_id_order(p.grains);
  } catch (const std::invalid_argument&) {
    throw h5::IoError(path + ": grain ids are not 1..N");
  }
  return p;
}

}  // namespace gd
