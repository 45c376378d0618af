// Python values as TOML: a scenario or a task's options given as a dict become the table a file
// with the same keys would hold. bool, int, float, str, lists and dicts (nested), numpy scalars
// and arrays; anything else, and a NaN or an infinity, is a ValueError naming the key.
#pragma once

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <string>

namespace singletrack::python {

// `what` names the dict in errors ("scenario", "options").
toml::table toml_table(const pybind11::dict& dict, const std::string& what);
// One --set value: its TOML text ("5", "true", "\"velodrome\"", "[1.0, 2.0]").
std::string toml_value_text(const pybind11::handle& value, const std::string& what,
                            const std::string& key);
// A table's TOML text.
std::string toml_text(const toml::table& table);

}  // namespace singletrack::python
