#include "cli/config_command.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <variant>

#include "config/config.hpp"
#include "config/keys.hpp"

namespace gd {

CLI::App* add_config_subcommand(CLI::App& app, ConfigArgs& a) {
  auto* c = app.add_subcommand(
      "config", "check a config file and print it resolved, with every default; or, with --keys, "
                "list the keys a config may hold");
  auto* file = c->add_option("CONFIG", a.config, "TOML config file");
  auto* sets = c->add_option("--set", a.overrides, "override a key: section.key=value (repeatable)");
  auto* keys = c->add_flag("--keys", a.keys,
                           "list every key: type, default, range, roles (model, packing, resume, ...) "
                           "and description");
  c->add_flag("--json", a.json, "with --keys: as a JSON array of objects")->needs(keys);
  keys->excludes(file)->excludes(sets);
  c->callback([&a] {
    if (!a.keys && a.config.empty()) throw CLI::RequiredError("CONFIG (or --keys)");
  });
  return c;
}

std::string keys_json() {
  using Json = nlohmann::ordered_json;
  Json all = Json::array();
  for (const ConfigKey& k : config_keys()) {
    Json o;
    o["key"] = k.key();
    o["type"] = type_name(k.type());
    if (k.required)
      o["default"] = nullptr;
    else
      std::visit(
          [&](const auto& d) {
            if constexpr (std::is_same_v<std::decay_t<decltype(d)>, std::string_view>)
              o["default"] = std::string(d);
            else
              o["default"] = d;
          },
          k.def);
    o["required"] = k.required;
    if (k.type() == KeyType::real || k.type() == KeyType::integer) {
      auto bound = [&](double v) -> Json {
        if (!std::isfinite(v)) return nullptr;
        if (k.type() == KeyType::integer) return long(v);
        return v;
      };
      o["min"] = bound(k.min);
      o["max"] = bound(k.max);
      o["min_exclusive"] = k.min_open;
      o["max_exclusive"] = k.max_open;
    }
    if (!k.choices.empty()) {
      Json ch = Json::array();
      for (std::string_view c : k.choices) ch.push_back(std::string(c));
      o["choices"] = ch;
    }
    if (!k.relation.empty()) o["relation"] = std::string(k.relation);
    Json roles = Json::array();
    for (std::string_view r : role_names(k.roles)) roles.push_back(std::string(r));
    o["roles"] = roles;
    o["description"] = std::string(k.description);
    all.push_back(o);
  }
  return all.dump(2) + "\n";
}

std::string keys_text() {
  std::size_t w_key = 0, w_def = 0, w_range = 0;
  for (const ConfigKey& k : config_keys()) {
    w_key = std::max(w_key, k.key().size());
    w_def = std::max(w_def, k.required ? std::size_t(8) : default_text(k).size());
    w_range = std::max(w_range, k.range_text().size());
  }
  std::string s = fmt::format("{:<{}}  {:<7}  {:<{}}  {:<{}}  {}\n", "key", w_key, "type", "default",
                              w_def, "range", w_range, "roles");
  for (const ConfigKey& k : config_keys()) {
    std::string roles;
    for (std::string_view r : role_names(k.roles)) roles += (roles.empty() ? "" : ", ") + std::string(r);
    s += fmt::format("{:<{}}  {:<7}  {:<{}}  {:<{}}  {}\n", k.key(), w_key, type_name(k.type()),
                     k.required ? "required" : default_text(k), w_def, k.range_text(), w_range, roles);
    s += fmt::format("    {}\n", k.description);
    if (!k.relation.empty()) s += fmt::format("    also: {}\n", k.relation);
  }
  s += "\nroles:\n";
  for (const RoleInfo& r : config_roles()) s += fmt::format("  {:<9} {}\n", r.name, r.meaning);
  return s;
}

int config_command(const ConfigArgs& a) {
  if (a.keys) {
    std::fputs((a.json ? keys_json() : keys_text()).c_str(), stdout);
    return 0;
  }
  std::fputs(load_config(a.config, a.overrides).to_toml().c_str(), stdout);
  return 0;
}

}  // namespace gd
