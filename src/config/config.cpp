#include "config/config.hpp"

#include "config/keys.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>
#include <type_traits>
#include <variant>

namespace gd {

namespace {

[[noreturn]] void fail(const std::string& source, std::string_view key, const std::string& what) {
  throw ConfigError(source + ": " + (key.empty() ? "" : "key '" + std::string(key) + "': ") + what);
}

bool known_section(std::string_view section) {
  for (const ConfigKey& k : config_keys())
    if (k.section == section) return true;
  return false;
}

// Store a TOML value into its slot, checking the type. Integers are accepted where a
// real is expected; reals are never truncated into integers.
void assign(const ConfigKey& f, Config& c, const toml::node& v, const std::string& where) {
  auto expect = [&](bool ok, const char* wanted) {
    if (ok) return;
    std::ostringstream got;
    got << v.type();
    fail(where, f.key(), std::string("expected ") + wanted + ", got " + got.str());
  };
  std::visit(
      [&](auto* slot) {
        using T = std::remove_pointer_t<decltype(slot)>;
        if constexpr (std::is_same_v<T, double>) {
          expect(v.is_number(), "a number");
          *slot = v.value<double>().value();
        } else if constexpr (std::is_same_v<T, long>) {
          expect(v.is_integer(), "an integer");
          *slot = long(v.value<std::int64_t>().value());
        } else if constexpr (std::is_same_v<T, bool>) {
          expect(v.is_boolean(), "true or false");
          *slot = v.value<bool>().value();
        } else if constexpr (std::is_same_v<T, Vec3>) {
          const toml::array* a = v.as_array();
          expect(a && a->size() == 3 && std::all_of(a->begin(), a->end(),
                                                     [](const toml::node& e) { return e.is_number(); }),
                 "an array of three numbers");
          for (std::size_t e = 0; e < 3; ++e) (*slot)[e] = (*a)[e].value<double>().value();
        } else {
          expect(v.is_string(), "a string");
          *slot = v.value<std::string>().value();
        }
      },
      f.bind(c));
}

// `overridden` lists the keys set with --set, so a message points at where a value came from.
void check(const Config& c, const std::vector<std::string>& overridden) {
  const std::string& s = c.source;
  auto require = [&](bool ok, std::string_view key, const std::string& what) {
    if (ok) return;
    const bool from_set =
        std::find(overridden.begin(), overridden.end(), std::string(key)) != overridden.end();
    fail(from_set ? "--set" : s, key, what);
  };
  // Each key on its own: its range or allowed values (keys.cpp).
  Config copy = c;
  for (const ConfigKey& k : config_keys()) {
    const std::string why = k.refusal(k.bind(copy));
    require(why.empty(), k.key(), why);
  }
  // Conditions between keys (each key's `relation` in keys.cpp).
  const auto& sy = c.system;
  require(sy.radius >= 0.5 * sy.intruder_diameter + 1.0, "system.radius",
          "must be at least intruder_diameter / 2 + 1 (the intruder and a grain beside it)");
  require(sy.wall_contact == "surface" || sy.wall == "smooth", "system.wall_contact",
          "centre is a reading of the smooth wall; the bumpy wall's grains sit outside R");
  require(c.packing.protocol != "compress" || c.packing.start_phi < sy.phi, "packing.start_phi",
          "must be below system.phi: the compression starts looser than its target");
  require(sy.length >= 3.0 * (1.0 + c.engine.skin) && sy.length >= sy.intruder_diameter + 1.0,
          "system.length", "must be at least 3 (1 + skin) and intruder_diameter + 1");
  // The shortest contact is an undamped grain pair (mu = 1/2): damping only lengthens it.
  const double t_contact = contact_time(ContactLaw{c.contact.k, 0.0}, 0.5);
  require(t_contact / c.run.dt >= 20, "run.dt",
          "too large: a grain contact (t_c = " + std::to_string(t_contact) + ") would last " +
              std::to_string(t_contact / c.run.dt) + " steps, fewer than 20");
  require((c.run.steps > 0) != (c.run.duration > 0), "run.steps",
          "give exactly one of run.steps and run.duration, positive");
}

}  // namespace

namespace {
// A key the table does not have: a retired one is dropped where `stored` and its value is
// an old one, refused with its reason otherwise; any other is unknown.
void not_a_key(const std::string& source, const std::string& sec, std::string_view name,
               const toml::node* value, bool stored) {
  const std::string key = sec + "." + std::string(name);
  const RetiredKey* r = find_retired_key(sec, name);
  if (!r) fail(source, key, "unknown key");
  std::string text;
  if (value && value->is_string()) text = value->as_string()->get();
  if (value && value->is_integer()) text = std::to_string(value->as_integer()->get());
  const bool old_value = std::find(r->values.begin(), r->values.end(), text) != r->values.end();
  if (stored && old_value) return;
  fail(source, key, "retired: " + std::string(r->why) + "; remove the key");
}

Config parse(std::string_view text, const std::string& source,
             const std::vector<std::string>& overrides, bool stored) {
  toml::table doc;
  try {
    doc = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(source + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                      ": malformed TOML: " + std::string(e.description()));
  }
  Config c;
  c.source = source;
  for (auto&& [sname, snode] : doc) {
    const std::string sec(sname.str());
    if (!known_section(sec)) fail(source, sec, "unknown section [" + sec + "]");
    const toml::table* t = snode.as_table();
    if (!t) fail(source, sec, "expected a [" + sec + "] table");
    for (auto&& [kname, knode] : *t) {
      const ConfigKey* f = find_config_key(sec, kname.str());
      if (!f) {
        not_a_key(source, sec, kname.str(), &knode, stored);
        continue;
      }
      assign(*f, c, knode, source);
    }
  }
  std::vector<std::string> given;
  for (const std::string& o : overrides) {
    const auto eq = o.find('='), dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
      throw ConfigError("--set " + o + ": expected section.key=value");
    const std::string sec = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1);
    const ConfigKey* f = find_config_key(sec, key);
    if (!f) not_a_key("--set", sec, key, nullptr, false);
    const std::string value = o.substr(eq + 1);
    toml::table one;
    try {
      one = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      one = toml::table{{"v", value}};  // a bare word: a string
    }
    assign(*f, c, *one.get("v"), "--set");
    given.push_back(f->key());
  }
  for (const ConfigKey& f : config_keys()) {
    if (!f.required) continue;
    const bool in_file = doc.at_path(f.key()).node() != nullptr;
    if (!in_file && std::find(given.begin(), given.end(), f.key()) == given.end())
      fail(source, f.key(), "required key missing");
  }
  check(c, given);
  return c;
}
}  // namespace

Config parse_config(std::string_view text, const std::string& source,
                    const std::vector<std::string>& overrides) {
  return parse(text, source, overrides, false);
}

Config parse_stored_config(std::string_view text, const std::string& source) {
  return parse(text, source, {}, true);
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open config file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_config(ss.str(), path, overrides);
}

long Config::total_steps() const {
  return run.steps > 0 ? run.steps : std::lround(run.duration / run.dt);
}

Cylinder Config::cylinder() const {
  // The engine's radius is that of the surface the particles touch; with the contact at the
  // centre it lies half a grain beyond R. N (grain_count) always counts from R.
  const double surface = system.wall_contact == "centre" ? system.radius + kGrainRadius : system.radius;
  return Cylinder{surface, system.length};
}

EngineParams Config::engine_params() const {
  EngineParams p;
  p.cylinder = cylinder();
  p.law = ContactLaw{contact.k, contact.zeta};
  p.law.mu = contact.friction;
  p.law.kt = contact.tangential_stiffness * contact.k;
  p.law.gamma_t = contact.tangential_damping * contact.zeta;
  p.gravity = drive.gravity;
  p.wall = system.wall == "bumpy" ? EngineParams::Wall::Bumpy : EngineParams::Wall::Smooth;
  p.dt = run.dt;
  p.skin = engine.skin;
  p.external_force = drive.force;
  p.counterforce = drive.counterforce;
  return p;
}

std::vector<std::string> differing_keys(const Config& a, const Config& b) {
  std::vector<std::string> keys;
  Config ca = a, cb = b;
  for (const ConfigKey& f : config_keys()) {
    const bool same = std::visit(
        [&](auto* pa) {
          using T = std::remove_pointer_t<decltype(pa)>;
          return *pa == *std::get<T*>(f.bind(cb));
        },
        f.bind(ca));
    if (!same) keys.push_back(f.key());
  }
  return keys;
}

std::string Config::to_toml() const {
  toml::table root;
  Config copy = *this;
  for (const ConfigKey& f : config_keys()) {
    const std::string sec(f.section);
    if (!root.contains(sec)) root.insert(sec, toml::table{});
    toml::table& t = *root[sec].as_table();
    std::visit(
        [&](auto* slot) {
          using T = std::remove_pointer_t<decltype(slot)>;
          if constexpr (std::is_same_v<T, long>)
            t.insert(f.name, std::int64_t(*slot));
          else if constexpr (std::is_same_v<T, Vec3>)
            t.insert(f.name, toml::array{(*slot)[0], (*slot)[1], (*slot)[2]});
          else
            t.insert(f.name, *slot);
        },
        f.bind(copy));
  }
  std::ostringstream os;
  os << root << "\n";
  return os.str();
}

}  // namespace gd
