#include "analyze_command.hpp"

#include <fmt/core.h>

#include "config.hpp"
#include "run_file.hpp"
#include "summary.hpp"

namespace gd {

int analyze_command(const std::string& run_file, bool json) {
  const RunRecord r = read_run(run_file);
  const Config c = parse_config(r.config_toml, run_file + ":/parameters/config");
  const RunSummary s = summarize(r, c.output.sample_every, c.contact.k, c.contact.zeta);
  fmt::print("{}", json ? to_json(s) : to_text(s));
  return 0;
}

}  // namespace gd
