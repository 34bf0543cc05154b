// The table of config keys (src/config/keys.hpp): Config's defaults are the table's, every
// key parses and round-trips through to_toml(), a value outside a key's range is refused
// naming the key, and the roles give the key sets the resume check and the drag table
// used before they read them from the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

#include "config/config.hpp"
#include "config/keys.hpp"
#include "sim/system.hpp"

namespace gd {
namespace {

const std::string kBase = "[system]\nphi = 0.6\n[drive]\nforce = 0.1\n";

std::string error_of(const std::vector<std::string>& sets) {
  try {
    parse_config(kBase, "test.toml", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A real as TOML text (5.0, 1e-09), the way to_toml() and value_text() write it.
std::string fmt_real(double x) { return value_text(Slot(&x)); }

// The run length the parser insists on, unless the key under test is one of them.
std::vector<std::string> with_length(const ConfigKey& k, std::vector<std::string> sets) {
  if (k.key() != "run.steps" && k.key() != "run.duration") sets.push_back("run.steps=10");
  return sets;
}

// A valid value other than the default (where there is one), as --set text.
std::string other_value(const ConfigKey& k) {
  std::string s;
  switch (k.type()) {
    case KeyType::real: {
      const double d = std::get<double>(k.def);
      double v = d != 0 ? 1.5 * d : 1.0;
      if (std::isfinite(k.max) && v >= k.max) v = 0.5 * (k.min + k.max);
      return fmt_real(v);
    }
    case KeyType::integer: {
      const long d = std::get<long>(k.def);
      return std::to_string(double(d + 1) <= k.max ? d + 1 : d - 1);
    }
    case KeyType::boolean:
      return std::get<bool>(k.def) ? "false" : "true";
    case KeyType::vector:
      return "[0.0, 0.0, -0.01]";
    case KeyType::string:
      if (k.choices.empty()) return "\"pack.h5\"";
      return value_text(Slot(&(s = std::string(k.choices.back()))));
  }
  return "";
}

TEST(ConfigKeys, ConfigDefaultsAreTheTables) {
  Config c;
  for (const ConfigKey& k : config_keys()) {
    SCOPED_TRACE(k.key());
    std::visit(
        [&](auto* slot) {
          using T = std::remove_pointer_t<decltype(slot)>;
          if constexpr (std::is_same_v<T, std::string>)
            EXPECT_EQ(*slot, std::get<std::string_view>(k.def));
          else
            EXPECT_EQ(*slot, std::get<T>(k.def));  // throws if the default's type is not the slot's
        },
        k.bind(c));
  }
  // and the table's defaults are those docs/CONTRACTS.md / docs/USAGE.md promise
  EXPECT_EQ(c.run.dt, 1e-3);
  EXPECT_EQ(c.engine.skin, 0.05);
  EXPECT_EQ(c.output.sample_every, 100);
}

TEST(ConfigKeys, EachKeyOnceAndBoundToItsOwnMember) {
  std::vector<std::string> seen;
  std::vector<const void*> members;
  Config c;
  for (const ConfigKey& k : config_keys()) {
    EXPECT_EQ(std::find(seen.begin(), seen.end(), k.key()), seen.end()) << k.key();
    seen.push_back(k.key());
    const void* m = std::visit([](auto* p) -> const void* { return p; }, k.bind(c));
    EXPECT_EQ(std::find(members.begin(), members.end(), m), members.end()) << k.key();
    members.push_back(m);
    EXPECT_EQ(find_config_key(k.key()), &k);
    EXPECT_FALSE(k.description.empty()) << k.key();
    EXPECT_NE(k.roles, 0u) << k.key();
  }
}

TEST(ConfigKeys, EveryKeyParsesAndRoundTripsThroughToToml) {
  for (const ConfigKey& k : config_keys()) {
    SCOPED_TRACE(k.key());
    const std::string v = other_value(k);
    const Config a = parse_config(kBase, "t", with_length(k, {k.key() + "=" + v}));
    Config ca = a;
    EXPECT_EQ(value_text(k.bind(ca)), v);
    const Config b = parse_config(a.to_toml(), "resolved");
    Config cb = b;
    EXPECT_EQ(value_text(k.bind(cb)), v);
    EXPECT_EQ(b.to_toml(), a.to_toml());
    EXPECT_TRUE(differing_keys(a, b).empty());
  }
}

TEST(ConfigKeys, ValuesOutsideTheRangeAreRefusedNamingTheKey) {
  int tried = 0;
  for (const ConfigKey& k : config_keys()) {
    SCOPED_TRACE(k.key());
    std::vector<std::string> bad;
    const bool integer = k.type() == KeyType::integer;
    auto text = [&](double x) { return integer ? std::to_string(long(x)) : fmt_real(x); };
    if (std::isfinite(k.min)) bad.push_back(text(k.min_open ? k.min : k.min - 1));
    if (std::isfinite(k.max)) bad.push_back(text(k.max_open ? k.max : k.max + 1));
    if (k.type() == KeyType::real) bad.push_back("nan");
    if (!k.choices.empty()) bad.push_back("\"no-such-value\"");
    for (const std::string& v : bad) {
      const std::string msg = error_of(with_length(k, {k.key() + "=" + v}));
      ASSERT_FALSE(msg.empty()) << v << " accepted";
      EXPECT_NE(msg.find("key '" + k.key() + "'"), std::string::npos) << msg;
      EXPECT_NE(msg.find("--set"), std::string::npos) << msg;
      ++tried;
    }
  }
  EXPECT_GT(tried, 30);
  // in a file, the file is named
  const std::string msg = [] {
    try {
      parse_config(kBase + "[engine]\nskin = 2.0\n[run]\nsteps = 1\n", "test.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_EQ(msg, "test.toml: key 'engine.skin': must lie in (0, 1], got 2.0");
}

// The retired keys are not in the table: a config cannot set them, `config --keys` does
// not list them.
TEST(ConfigKeys, RetiredKeysAreNotKeys) {
  for (const RetiredKey& r : retired_keys()) {
    EXPECT_EQ(find_config_key(r.section, r.name), nullptr) << r.name;
    EXPECT_FALSE(r.values.empty());
    EXPECT_FALSE(r.why.empty());
  }
}

// The keys a resumed run could change before the roles were in the table
// (check_same_run in src/cli/run_command.cpp: run.steps, run.duration, run.threads,
// output.checkpoint_every and packing.*).
TEST(ConfigKeys, ResumeMayChangeWhatItMayBefore) {
  EXPECT_EQ(keys_with_role(role::resume),
            (std::vector<std::string>{"run.steps", "run.duration", "run.threads",
                                      "output.checkpoint_every", "packing.tolerance",
                                      "packing.max_iterations", "packing.from"}));
}

// The keys the drag table compared before (src/analysis/drag_table.cpp: all but
// system.phi, system.intruder_diameter, drive.force, run.steps, run.duration, run.seed,
// run.threads, output.*, packing.*, engine.*), and the readings of the paper's protocol
// since (docs/validation/READINGS.md): the wall's contact position and the packing
// protocol, which the drag table keeps apart although packing.* is otherwise not physics.
TEST(ConfigKeys, ModelKeysAreWhatTheDragTableCompared) {
  EXPECT_EQ(keys_with_role(role::model),
            (std::vector<std::string>{"system.radius", "system.length", "system.wall",
                                      "system.wall_contact", "contact.k", "contact.zeta",
                                      "contact.friction", "contact.tangential_stiffness",
                                      "contact.tangential_damping", "drive.counterforce",
                                      "drive.gravity", "run.dt", "packing.protocol",
                                      "packing.start_phi", "packing.stages"}));
}

TEST(ConfigKeys, PackingKeysAreWhatThePackingIsMadeFrom) {
  EXPECT_EQ(keys_with_role(role::packing),
            (std::vector<std::string>{"system.phi", "system.intruder_diameter", "system.radius",
                                      "system.length", "system.wall", "system.wall_contact",
                                      "run.seed", "packing.tolerance", "packing.max_iterations",
                                      "packing.from", "packing.protocol", "packing.start_phi",
                                      "packing.stages"}));
}

TEST(ConfigKeys, RolesByName) {
  EXPECT_TRUE(key_has_role("run.threads", role::tuning));
  EXPECT_TRUE(key_has_role("run.threads", role::resume));
  EXPECT_FALSE(key_has_role("run.threads", role::model));
  EXPECT_FALSE(key_has_role("no.such_key", role::resume));
  EXPECT_EQ(role_names(role::model | role::packing),
            (std::vector<std::string_view>{"model", "packing"}));
  EXPECT_EQ(config_roles().size(), 9u);
}

}  // namespace
}  // namespace gd
