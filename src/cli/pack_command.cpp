#include "cli/pack_command.hpp"

#include <fmt/core.h>

#include "cli/common.hpp"
#include "io/pack_file.hpp"

namespace gd {

int pack_command(const Config& c, const std::string& out, bool force, int argc, char** argv) {
  const int threads = apply_threads(c);
  // Refuse before minimising, not after: the check is repeated when the file is written.
  { AtomicFile probe(out, force ? Overwrite::Allow : Overwrite::Refuse); }
  const PackingSpec spec = packing_spec(c);
  fmt::print("granudrag pack ({}): N = {} grains from phi = {} (docs/MODEL.md: N = round(phi (6 R^2 Lx - D^3))), "
             "{} threads\n", c.source, spec.n, c.system.phi, threads);
  if (spec.protocol == PackingSpec::Protocol::Compress)
    fmt::print("compression from phi {} in {} stages, FIRE after each\n", spec.start_phi, spec.stages);
  if (spec.cylinder.radius != c.system.radius)
    fmt::print("the wall meets the grains' centres at R = {}: its surface at {}\n", c.system.radius,
               spec.cylinder.radius);
  const Packing p = prepare_packing(c);
  Provenance prov = current_provenance(threads, argc, argv);
  prov.inputs.emplace_back(c.source, file_hash(c.source));
  write_packing(out, p, prov, force ? Overwrite::Allow : Overwrite::Refuse);
  print_packing_report(p);
  fmt::print("wrote {}\n", out);
  warn_if_unconverged(p);
  return 0;
}

}  // namespace gd
