// The run configuration: defaults, overrides, and a clear error for every kind of bad
// input, naming the file (or --set) and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config/config.hpp"

namespace gd {
namespace {

const std::string kMinimal = "[system]\nphi = 0.6\n[drive]\nforce = 0.1\n[run]\nsteps = 10\n";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_config(text, "test.toml", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsOfDesignMd) {
  const Config c = parse_config(kMinimal, "test.toml");
  EXPECT_EQ(c.system.phi, 0.6);
  EXPECT_EQ(c.system.intruder_diameter, 5.0);
  EXPECT_EQ(c.system.radius, 7.5);
  EXPECT_EQ(c.system.length, 60.0);
  EXPECT_EQ(c.system.wall, "smooth");
  EXPECT_EQ(c.contact.k, 1.0);
  EXPECT_EQ(c.contact.zeta, 0.1);
  EXPECT_EQ(c.run.dt, 1e-3);
  EXPECT_EQ(c.run.seed, 1);
  EXPECT_EQ(c.run.threads, 0);
  EXPECT_EQ(c.output.sample_every, 100);
  EXPECT_EQ(c.total_steps(), 10);
  const EngineParams p = c.engine_params();
  EXPECT_EQ(p.cylinder.radius, 7.5);
  EXPECT_EQ(p.external_force, 0.1);
  EXPECT_EQ(p.skin, 0.05);
}

TEST(Config, DurationGivesSteps) {
  const Config c = parse_config("[system]\nphi = 0.6\n[drive]\nforce = 0.1\n[run]\nduration = 2.5\n", "t");
  EXPECT_EQ(c.total_steps(), 2500);
}

TEST(Config, IntegersAreAcceptedAsReals) {
  EXPECT_EQ(parse_config(kMinimal + "[contact]\nk = 2\n", "t").contact.k, 2.0);
}

TEST(Config, SetOverridesFileValuesWithTomlTyping) {
  const Config c = parse_config(kMinimal, "t",
                                {"system.phi=0.62", "packing.protocol=compress", "run.seed=7",
                                 "packing.from=\"pack.h5\""});
  EXPECT_EQ(c.system.phi, 0.62);
  EXPECT_EQ(c.packing.protocol, "compress");  // a bare word is a string
  EXPECT_EQ(c.run.seed, 7);
  EXPECT_EQ(c.packing.from, "pack.h5");
}

// A retired key: refused in a config a user writes (file or --set), with its reason; in
// a stored config (an older run file's) dropped at its old values, refused at others.
TEST(Config, RetiredKeysReadOnlyInStoredConfigs) {
  const std::string old_engine = "[engine]\nstrategy = \"full\"\nsteps_per_sweep = 0\n";
  const std::string strategy = "[engine]\nstrategy = \"full\"\n";
  EXPECT_NE(error_of(kMinimal + strategy).find("key 'engine.strategy': retired: one force path"),
            std::string::npos)
      << error_of(kMinimal + strategy);
  EXPECT_NE(error_of(kMinimal, {"engine.steps_per_sweep=1"}).find("retired"), std::string::npos);
  const Config stored = parse_stored_config(kMinimal + old_engine, "run.h5:/parameters/config");
  EXPECT_EQ(stored.to_toml(), parse_config(kMinimal, "t").to_toml());  // nothing else changed
  EXPECT_EQ(stored.to_toml().find("strategy"), std::string::npos);     // and not written again
  EXPECT_THROW(parse_stored_config(kMinimal + "[engine]\nstrategy = \"half-stored\"\n", "s"),
               ConfigError);
  EXPECT_THROW(parse_stored_config(kMinimal + "[engine]\nsteps_per_sweep = 2\n", "s"), ConfigError);
  EXPECT_THROW(parse_stored_config(kMinimal + "[engine]\nno_such_key = 1\n", "s"), ConfigError);
}

TEST(Config, SetCanSupplyARequiredKey) {
  EXPECT_EQ(parse_config("[drive]\nforce = 0.1\n[run]\nsteps = 10\n", "t", {"system.phi=0.55"})
                .system.phi,
            0.55);
}

TEST(Config, ResolvedTomlReadsBackToTheSameConfig) {
  const Config a = parse_config(kMinimal, "t", {"contact.zeta=1.0", "output.snapshot_every=500"});
  const Config b = parse_config(a.to_toml(), "resolved");
  EXPECT_EQ(b.to_toml(), a.to_toml());
  EXPECT_EQ(b.contact.zeta, 1.0);
  EXPECT_EQ(b.output.snapshot_every, 500);
}

struct BadCase {
  const char* name;
  std::string text;
  std::vector<std::string> sets;
  const char* must_mention;
};

class BadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadConfig, FailsNamingTheKey) {
  const std::string msg = error_of(GetParam().text, GetParam().sets);
  ASSERT_FALSE(msg.empty()) << "accepted";
  EXPECT_NE(msg.find(GetParam().must_mention), std::string::npos) << msg;
  const bool from_set = !GetParam().sets.empty();
  EXPECT_NE(msg.find(from_set ? "--set" : "test.toml"), std::string::npos) << msg;
}

const std::string kRun = "[drive]\nforce = 0.1\n[run]\nsteps = 10\n";
INSTANTIATE_TEST_SUITE_P(
    Cases, BadConfig,
    ::testing::Values(
        BadCase{"malformed", "[system\nphi = 0.6\n", {}, "test.toml:1:"},
        BadCase{"wrong_type", "[system]\nphi = \"dense\"\n" + kRun, {}, "system.phi"},
        BadCase{"missing_required", kRun, {}, "system.phi"},
        BadCase{"unknown_key", kMinimal + "[contact]\nmu = 0.5\n", {}, "contact.mu"},
        BadCase{"unknown_section", kMinimal + "[gravity]\ng = 1\n", {}, "gravity"},
        BadCase{"section_not_table", "system = 1\n" + kRun, {}, "system"},
        BadCase{"phi_zero", "[system]\nphi = 0\n" + kRun, {}, "system.phi"},
        BadCase{"phi_above_fcc", "[system]\nphi = 0.75\n" + kRun, {}, "system.phi"},
        BadCase{"phi_nan", "[system]\nphi = nan\n" + kRun, {}, "system.phi"},
        BadCase{"force_inf", "[system]\nphi = 0.6\n[drive]\nforce = inf\n[run]\nsteps = 1\n", {}, "drive.force"},
        BadCase{"diameter_negative", kMinimal, {"system.intruder_diameter=-1"}, "system.intruder_diameter"},
        BadCase{"radius_too_small", "[system]\nphi = 0.6\nintruder_diameter = 14\n" + kRun, {}, "system.radius"},
        BadCase{"length_too_short", kMinimal, {"system.length=2"}, "system.length"},
        BadCase{"k_zero", kMinimal, {"contact.k=0"}, "contact.k"},
        BadCase{"zeta_negative", kMinimal, {"contact.zeta=-0.1"}, "contact.zeta"},
        BadCase{"dt_too_large", kMinimal, {"run.dt=0.2"}, "run.dt"},
        BadCase{"dt_negative", kMinimal, {"run.dt=-1e-3"}, "run.dt"},
        BadCase{"steps_and_duration", kMinimal + "duration = 5.0\n", {}, "run.steps"},
        BadCase{"no_length_of_run", "[system]\nphi = 0.6\n[drive]\nforce = 0.1\n", {}, "run.steps"},
        BadCase{"threads_real", kMinimal, {"run.threads=1.5"}, "run.threads"},
        BadCase{"seed_negative", kMinimal, {"run.seed=-3"}, "run.seed"},
        BadCase{"sample_every_zero", kMinimal, {"output.sample_every=0"}, "output.sample_every"},
        BadCase{"skin_zero", kMinimal, {"engine.skin=0"}, "engine.skin"},
        BadCase{"strategy_unknown", kMinimal, {"engine.strategy=fastest"}, "engine.strategy"},
        BadCase{"strategy_retired", kMinimal, {"engine.strategy=half-stored"}, "engine.strategy"},
        BadCase{"steps_per_sweep_two_retired", kMinimal, {"engine.steps_per_sweep=2"},
                "engine.steps_per_sweep"},
        BadCase{"steps_per_sweep_negative", kMinimal, {"engine.steps_per_sweep=-1"},
                "engine.steps_per_sweep"},
        BadCase{"wall_unknown", kMinimal, {"system.wall=sticky"}, "system.wall"},
        BadCase{"set_unknown_key", kMinimal, {"system.gravity=1"}, "system.gravity"},
        BadCase{"set_without_value", kMinimal, {"system.phi"}, "section.key=value"}),
    [](const ::testing::TestParamInfo<BadCase>& param) { return std::string(param.param.name); });

TEST(Config, MissingFileIsAConfigError) {
  EXPECT_THROW(load_config("/nonexistent/granudrag.toml"), ConfigError);
}

}  // namespace
}  // namespace gd
