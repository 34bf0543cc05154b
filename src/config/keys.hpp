// src/config/keys.hpp: every config key, declared once (keys.cpp): its section and name,
// type, default, range or allowed values, whether it is required, a line of description
// and its roles. Config's defaults, the parser's type and range checks, --set, to_toml(),
// the resume check (src/cli/run_command.cpp), the drag table's model check
// (src/analysis/drag_table.cpp) and `granudrag config --keys [--json]` (which the sweep
// workflow, python/granudrag_tools/sweeps.py, reads) all read this table.
#pragma once
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "config/config.hpp"

namespace gd {

// What a key is for; a key may have several. Bits of ConfigKey::roles.
namespace role {
// Defines the physics of a model: runs that differ in it are different models, which the
// drag table refuses to tabulate together (unless --allow-mixed).
inline constexpr unsigned model = 1u << 0;
// The physics of one point of a model (phi, D, F_ex): they label the drag table's rows.
inline constexpr unsigned point = 1u << 1;
// One member of an ensemble (the seed): runs that differ only in it are averaged in a row.
inline constexpr unsigned ensemble = 1u << 2;
// How long the run is.
inline constexpr unsigned length = 1u << 3;
// The packing is made from it: runs that agree on these share a packing (the workflow).
inline constexpr unsigned packing = 1u << 4;
// What is written, never the trajectory.
inline constexpr unsigned output = 1u << 5;
// Speed only, never the physics. The trajectory is the same (run.threads: the bits are
// reproducible at a fixed thread count, which the output records).
inline constexpr unsigned tuning = 1u << 6;
// A safety limit: stops a run that breaks it, never changes its trajectory.
inline constexpr unsigned limit = 1u << 7;
// May change when a run is resumed (granudrag run --resume).
inline constexpr unsigned resume = 1u << 8;
}  // namespace role

struct RoleInfo {
  unsigned bit;
  std::string_view name, meaning;
};
// Every role, in bit order, with its name (as in `granudrag config --keys --json`).
std::span<const RoleInfo> config_roles();

enum class KeyType { real, integer, boolean, string, vector };
// "float", "integer", "boolean", "string" (TOML's names), "vector" (an array of 3 floats)
const char* type_name(KeyType t);

using Slot = std::variant<double*, long*, bool*, std::string*, Vec3*>;
// A default; its alternative is the key's type (the same order as Slot's).
using KeyValue = std::variant<double, long, bool, std::string_view, Vec3>;

struct ConfigKey {
  std::string_view section, name;
  KeyValue def;           // the default (for a required key: only its type)
  bool required = false;
  // Numbers: the range, [min, max] or open at an end; values must also be finite.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  std::vector<std::string_view> choices = {};  // strings: the values allowed (empty: any)
  unsigned roles = 0;
  std::string_view description = {};
  std::string_view relation = {};  // a condition on other keys too, checked by the parser ("": none)
  Slot (*bind)(Config&) = nullptr;      // where the value lives in Config

  std::string key() const { return std::string(section) + "." + std::string(name); }
  KeyType type() const { return KeyType(def.index()); }
  bool has(unsigned r) const { return (roles & r) != 0; }
  bool bounded() const;  // a number with a finite min or max
  // "(0, 0.74)", "[0, 4096]", "> 0", ">= 1", "any" for numbers; "\"a\", \"b\"" for choices;
  // "" for free strings and booleans.
  std::string range_text() const;
  // "" if `v` (of this key's type) is allowed, else what is wrong ("must lie in (0, 1], got 2").
  std::string refusal(const Slot& v) const;
};

// Every key, in the order of to_toml() and of the listing.
std::span<const ConfigKey> config_keys();
// "section.name" -> its entry, nullptr if unknown.
const ConfigKey* find_config_key(std::string_view key);

// A key that is gone: the configs stored in older run files hold it, at a value that
// meant what the code does now (`values`, as TOML writes them: a string's text, an
// integer's digits). Reading such a stored config drops it; a config a user writes is
// refused with `why`.
struct RetiredKey {
  std::string_view section, name;
  std::vector<std::string_view> values;
  std::string_view why;
};
std::span<const RetiredKey> retired_keys();
const RetiredKey* find_retired_key(std::string_view section, std::string_view name);
const ConfigKey* find_config_key(std::string_view section, std::string_view name);
// Whether the key ("section.name") has the role; false for an unknown key.
bool key_has_role(std::string_view key, unsigned r);
// The keys with the role, in table order.
std::vector<std::string> keys_with_role(unsigned r);
// The names of the roles in `roles`, in bit order.
std::vector<std::string_view> role_names(unsigned roles);

// A key's value in `c` (or its default) as TOML text: 0.001, 5, true, "full".
std::string value_text(const Slot& v);
std::string default_text(const ConfigKey& k);

}  // namespace gd
