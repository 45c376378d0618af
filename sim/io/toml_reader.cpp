#include "singletrack/toml_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"

namespace singletrack::io {

namespace {
std::string describe_range(Range r) {
  std::ostringstream s;
  if (r.min > -1e299 && r.max < 1e299)
    s << "must be in " << (r.min_exclusive ? "(" : "[") << r.min << ", " << r.max << "]";
  else if (r.min > -1e299)
    s << (r.min_exclusive ? "must be greater than " : "must be at least ") << r.min;
  else
    s << "must be at most " << r.max;
  return s.str();
}

toml::table parse_with_errors(std::string_view text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(name,
                     "line " + std::to_string(b.line) + ", column " + std::to_string(b.column),
                     std::string(e.description()));
  }
}
}  // namespace

std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(name, "file", "not found or not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(name, "file", "cannot read size: " + ec.message());
  if (size > max_bytes)
    throw InputError(name, "file", "larger than " + std::to_string(max_bytes) + " bytes");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "file", "cannot open");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (!in && !in.eof()) throw InputError(name, "file", "read failed");
  return buf.str();
}

toml::table parse_toml_file(const std::filesystem::path& file) {
  return parse_with_errors(read_text_file(file), file.string());
}

toml::table parse_toml_text(const std::string& text, const std::string& name) {
  return parse_with_errors(text, name);
}

std::optional<double> as_number(const toml::node& node) {
  if (auto f = node.as_floating_point()) return f->get();
  if (auto i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

TableReader::TableReader(const toml::table& table, std::string file, std::string path)
    : table_(table), file_(std::move(file)), path_(std::move(path)) {}

void TableReader::fail(const std::string& key, const std::string& reason) const {
  throw InputError(file_, key_path(key), reason);
}

bool TableReader::has(const std::string& key) const {
  return table_.contains(key);
}

const toml::node* TableReader::get(const std::string& key) const {
  used_.insert(key);
  return table_.get(key);
}

double TableReader::checked(const std::string& key, const toml::node& node, Range range) const {
  const auto v = as_number(node);
  if (!v) fail(key, "expected a number");
  if (!std::isfinite(*v)) fail(key, "must be a finite number");
  const bool below = range.min_exclusive ? !(*v > range.min) : !(*v >= range.min);
  if (below || !(*v <= range.max))
    fail(key, describe_range(range) + " (got " + std::to_string(*v) + ")");
  return *v;
}

double TableReader::number(const std::string& key, Range range) const {
  const auto* node = get(key);
  if (!node) fail(key, "missing");
  return checked(key, *node, range);
}

double TableReader::number_or(const std::string& key, double fallback, Range range) const {
  const auto* node = get(key);
  return node ? checked(key, *node, range) : fallback;
}

std::int64_t TableReader::integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
  const auto* node = get(key);
  if (!node) fail(key, "missing");
  const auto* i = node->as_integer();
  if (!i) fail(key, "expected an integer");
  const std::int64_t v = i->get();
  if (v < lo || v > hi)
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
                  std::to_string(v) + ")");
  return v;
}

std::int64_t TableReader::integer_or(const std::string& key, std::int64_t fallback, std::int64_t lo,
                                     std::int64_t hi) const {
  return has(key) ? integer(key, lo, hi) : (used_.insert(key), fallback);
}

std::string TableReader::string(const std::string& key) const {
  const auto* node = get(key);
  if (!node) fail(key, "missing");
  const auto* s = node->as_string();
  if (!s) fail(key, "expected a string");
  return s->get();
}

std::string TableReader::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : (used_.insert(key), fallback);
}

bool TableReader::boolean(const std::string& key) const {
  const auto* node = get(key);
  if (!node) fail(key, "missing");
  const auto* b = node->as_boolean();
  if (!b) fail(key, "expected true or false");
  return b->get();
}

bool TableReader::boolean_or(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : (used_.insert(key), fallback);
}

std::vector<double> TableReader::numbers(const std::string& key, std::size_t count,
                                         Range range) const {
  return number_list(key, count, count, range);
}

std::vector<double> TableReader::number_list(const std::string& key, std::size_t min_count,
                                             std::size_t max_count, Range range) const {
  const auto* node = get(key);
  if (!node) fail(key, "missing");
  const auto* arr = node->as_array();
  if (!arr || arr->size() < min_count || arr->size() > max_count)
    fail(key, min_count == max_count
                  ? "expected an array of " + std::to_string(min_count) + " numbers"
                  : "expected an array of " + std::to_string(min_count) + " to " +
                        std::to_string(max_count) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < arr->size(); ++i) out.push_back(checked(key, *arr->get(i), range));
  return out;
}

std::optional<TableReader> TableReader::table(const std::string& key) const {
  const auto* node = get(key);
  if (!node) return std::nullopt;
  const auto* t = node->as_table();
  if (!t) fail(key, "expected a table");
  return TableReader(*t, file_, key_path(key));
}

TableReader TableReader::required_table(const std::string& key) const {
  auto t = table(key);
  if (!t) fail(key, "missing table");
  return *t;
}

std::vector<TableReader> TableReader::array_of_tables(const std::string& key) const {
  std::vector<TableReader> out;
  const auto* node = get(key);
  if (!node) return out;
  const auto* arr = node->as_array();
  if (!arr) fail(key, "expected an array of tables ([[" + key + "]])");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto* t = arr->get(i)->as_table();
    if (!t) fail(key, "entry " + std::to_string(i) + " is not a table");
    out.emplace_back(*t, file_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void TableReader::finish() const {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (!used_.count(key)) fail(key, "unknown key");
  }
}

}  // namespace singletrack::io
