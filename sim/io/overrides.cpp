#include "io/overrides.hpp"

#include <cmath>
#include <vector>

#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack::io {

namespace {

void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key, out);
    else
      out.emplace_back(key, &v);
  }
}

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

}  // namespace

void apply_dotted_overrides(toml::table& base, const toml::table& overrides,
                            const std::string& file, const std::string& prefix) {
  std::vector<std::pair<std::string, const toml::node*>> flat;
  flatten(overrides, "", flat);
  for (const auto& [key, value] : flat) {
    const std::string where = prefix.empty() ? key : prefix + "." + key;
    const auto parts = split_dots(key);
    toml::table* parent = &base;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      auto* next = parent->get(parts[i]);
      parent = next ? next->as_table() : nullptr;
      if (!parent) throw InputError(file, where, "unknown parameter (no table '" + parts[i] + "')");
    }
    toml::node* target = parent->get(parts.back());
    if (!target || target->is_table() || target->is_array_of_tables())
      throw InputError(file, where, "unknown parameter");
    if (target->is_number()) {
      const auto v = as_number(*value);
      if (!v) throw InputError(file, where, "expected a number");
      if (!std::isfinite(*v)) throw InputError(file, where, "must be a finite number");
      if (target->is_integer()) {
        if (!value->is_integer()) throw InputError(file, where, "expected an integer");
        parent->insert_or_assign(parts.back(), value->as_integer()->get());
      } else {
        parent->insert_or_assign(parts.back(), *v);
      }
    } else if (target->is_boolean()) {
      if (!value->is_boolean()) throw InputError(file, where, "expected true or false");
      parent->insert_or_assign(parts.back(), value->as_boolean()->get());
    } else if (target->is_string()) {
      if (!value->is_string()) throw InputError(file, where, "expected a string");
      parent->insert_or_assign(parts.back(), value->as_string()->get());
    } else if (target->is_array()) {
      const auto* arr = value->as_array();
      const auto* old = target->as_array();
      if (!arr || arr->size() != old->size())
        throw InputError(file, where,
                         "expected an array of " + std::to_string(old->size()) + " values");
      parent->insert_or_assign(parts.back(), *arr);
    } else {
      throw InputError(file, where, "this parameter cannot be overridden");
    }
  }
}

}  // namespace singletrack::io
