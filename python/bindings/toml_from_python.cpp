#include "toml_from_python.hpp"

#include <cmath>
#include <sstream>

#include "singletrack/error.hpp"

namespace py = pybind11;

namespace singletrack::python {

namespace {

[[noreturn]] void refuse(const std::string& what, const std::string& key,
                         const std::string& reason) {
  throw InputError(what, key, reason);
}

// A value for a key: inserted into `table` (dicts become tables, lists arrays).
void insert_value(toml::table& table, const std::string& name, const py::handle& value,
                  const std::string& what, const std::string& key);

toml::array toml_array(const py::handle& sequence, const std::string& what,
                       const std::string& key) {
  toml::array out;
  std::size_t i = 0;
  for (const py::handle item : sequence) {
    toml::table one;
    insert_value(one, "v", item, what, key + "[" + std::to_string(i++) + "]");
    out.push_back(*one.get("v"));
  }
  return out;
}

void insert_value(toml::table& table, const std::string& name, const py::handle& value,
                  const std::string& what, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) {
    table.insert_or_assign(name, value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    table.insert_or_assign(name, value.cast<std::int64_t>());
  } else if (py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (!std::isfinite(v)) refuse(what, key, "must be a finite number");
    table.insert_or_assign(name, v);
  } else if (py::isinstance<py::str>(value)) {
    table.insert_or_assign(name, value.cast<std::string>());
  } else if (py::isinstance<py::dict>(value)) {
    table.insert_or_assign(name, toml_table(value.cast<py::dict>(), what + ": " + key));
  } else if (py::hasattr(value, "__fspath__")) {  // a pathlib.Path
    table.insert_or_assign(name, py::str(value.attr("__fspath__")()).cast<std::string>());
  } else if (py::hasattr(value, "dtype") && py::hasattr(value, "tolist")) {
    // numpy scalars and arrays: as the Python values they stand for.
    insert_value(table, name, value.attr("tolist")(), what, key);
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    table.insert_or_assign(name, toml_array(value, what, key));
  } else {
    refuse(what, key,
           "a " + py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
               " cannot be a TOML value (use a number, bool, string, list or dict)");
  }
}

}  // namespace

toml::table toml_table(const py::dict& dict, const std::string& what) {
  toml::table out;
  for (const auto& [k, v] : dict) {
    if (!py::isinstance<py::str>(k))
      refuse(what, py::str(k).cast<std::string>(), "keys must be strings");
    const std::string key = k.cast<std::string>();
    insert_value(out, key, v, what, key);
  }
  return out;
}

std::string toml_text(const toml::table& table) {
  std::ostringstream out;
  out << toml::toml_formatter(table, toml::format_flags::allow_unicode_strings);
  return out.str();
}

std::string toml_value_text(const py::handle& value, const std::string& what,
                            const std::string& key) {
  if (py::isinstance<py::dict>(value))
    refuse(what, key, "a table here: set its keys one by one, dotted (params.\"a.b\" = 1)");
  toml::table one;
  insert_value(one, "v", value, what, key);
  const std::string text = toml_text(one);  // "v = VALUE\n"
  const auto eq = text.find('=');
  std::string v = text.substr(eq + 1);
  v.erase(0, v.find_first_not_of(' '));
  while (!v.empty() && (v.back() == '\n' || v.back() == ' ')) v.pop_back();
  return v;
}

}  // namespace singletrack::python
