#include "analysis/run_settings.hpp"

#include "config/config.hpp"

namespace gd {

RunSettings run_settings(const RunRecord& r, const std::string& path) {
  const Config c = parse_stored_config(r.config_toml, path + ":/parameters/config");
  RunSettings s;
  s.sample_every = c.output.sample_every;
  s.k = c.contact.k;
  s.zeta = c.contact.zeta;
  s.counterforce = c.drive.counterforce;
  return s;
}

}  // namespace gd
