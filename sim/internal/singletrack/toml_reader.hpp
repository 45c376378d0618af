// The configuration API: strict reading of TOML content files, for the simulation and for every
// program built on it (the player's input settings, the track generators, the bakers). Every
// value is type- and range-checked, NaN and Inf are refused, and any key nobody asked for is an
// error naming it: an InputError carrying the file, the full dotted key and the reason.
//
//   const toml::table doc = io::parse_toml_file(path);
//   io::TableReader root(doc, path.string());
//   const double mass = root.number("mass_kg", io::positive());
//   const auto gears = root.required_table("engine").number_list("gear_ratios", 1, 10);
//   root.finish();  // a key in the file that nothing read is an error
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "singletrack/limits.hpp"

namespace singletrack::io {

// Reads a whole text file of at most max_bytes. Throws InputError(file, "file", why).
std::string read_text_file(const std::filesystem::path& file,
                           std::uintmax_t max_bytes = limits::kMaxTextFileBytes);
// Reads and parses a TOML file (size-limited). Throws InputError(file, "line L, column C", why).
toml::table parse_toml_file(const std::filesystem::path& file);
// Parses TOML text that came from somewhere other than a file (name is used in errors).
toml::table parse_toml_text(const std::string& text, const std::string& name);

struct Range {
  double min = -1e300;
  double max = 1e300;
  bool min_exclusive = false;
};
inline Range positive() {
  return {0.0, 1e300, true};
}
inline Range non_negative() {
  return {0.0, 1e300, false};
}
inline Range between(double lo, double hi) {
  return {lo, hi, false};
}

class TableReader {
 public:
  TableReader(const toml::table& table, std::string file, std::string path = "");

  bool has(const std::string& key) const;
  double number(const std::string& key, Range range = {}) const;
  double number_or(const std::string& key, double fallback, Range range = {}) const;
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const;
  std::int64_t integer_or(const std::string& key, std::int64_t fallback, std::int64_t lo,
                          std::int64_t hi) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // A fixed-length array of numbers, e.g. origin = [x, y].
  std::vector<double> numbers(const std::string& key, std::size_t count, Range range = {}) const;
  // An array of min_count..max_count numbers, e.g. a gearbox's ratios.
  std::vector<double> number_list(const std::string& key, std::size_t min_count,
                                  std::size_t max_count, Range range = {}) const;
  std::optional<TableReader> table(const std::string& key) const;
  TableReader required_table(const std::string& key) const;
  std::vector<TableReader> array_of_tables(const std::string& key) const;
  // Marks a key as read without reading it (its owner handles it).
  void accept(const std::string& key) const { used_.insert(key); }

  // Throws on the first key present in the table that was never read.
  void finish() const;

  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  const toml::table& raw() const { return table_; }

 private:
  const toml::node* get(const std::string& key) const;
  double checked(const std::string& key, const toml::node& node, Range range) const;

  const toml::table& table_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

// A number node's value as double (integers allowed), or nullopt for other types.
std::optional<double> as_number(const toml::node& node);

}  // namespace singletrack::io
