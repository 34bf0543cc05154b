// src/analysis/run_settings.hpp: what the analysis of a run needs from its resolved config
// (/parameters/config), as plain values, so that the analysis itself reads no config.
#pragma once
#include <string>

#include "io/run_file.hpp"

namespace gd {

struct RunSettings {
  long sample_every = 0;      // output.sample_every
  double k = 0, zeta = 0;     // contact.k, contact.zeta
  bool counterforce = false;  // drive.counterforce
};

// Parses the record's stored config (src/config; defined in granudrag_analysis_config, not
// in granudrag_analysis). Throws ConfigError naming `path`:/parameters/config.
RunSettings run_settings(const RunRecord& r, const std::string& path);

}  // namespace gd
