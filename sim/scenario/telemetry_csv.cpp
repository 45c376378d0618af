#include "singletrack/telemetry_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"
#include "singletrack/text_format.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

namespace {

bool read_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

int TelemetryTable::index(const std::string& column) const {
  const auto it = std::find(columns.begin(), columns.end(), column);
  return it == columns.end() ? -1 : int(it - columns.begin());
}

std::vector<double> TelemetryTable::numbers(const std::string& column) const {
  const int i = index(column);
  if (i < 0) throw InputError(file, column, "no such column");
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) {
    double v;
    out.push_back(read_number(r[std::size_t(i)], v) ? v : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

bool TelemetryTable::numeric(const std::string& column) const {
  const int i = index(column);
  if (i < 0) return false;
  double v;
  return std::all_of(rows.begin(), rows.end(),
                     [&](const auto& r) { return read_number(r[std::size_t(i)], v); });
}

TelemetryTable parse_telemetry_csv(const std::string& text, const std::string& name) {
  TelemetryTable t;
  t.file = name;
  // Records, not lines: a quoted text field may hold commas and line breaks (RFC 4180).
  const std::vector<io::CsvRecord> records = io::csv_records(text, name);
  if (records.empty()) throw InputError(name, "line 0", "empty file");
  for (std::size_t n = 0; n < records.size(); ++n) {
    const auto fail = [&](const std::string& why) {
      throw InputError(name, "line " + std::to_string(records[n].line), why);
    };
    const std::vector<std::string>& fields = records[n].fields;
    if (n == 0) {
      t.columns = fields;
      if (t.columns.size() < 2 || t.columns.front() != "t")
        fail("not telemetry CSV: the header must begin with 't,'");
      for (const auto& c : t.columns)
        if (c.empty()) fail("an empty column name in the header");
      continue;
    }
    if (fields.size() == 1 && fields.front().empty()) continue;  // a blank line
    if (fields.size() != t.columns.size())
      fail(std::to_string(fields.size()) + " fields, the header has " +
           std::to_string(t.columns.size()));
    double v;
    if (!read_number(fields.front(), v) || !std::isfinite(v)) fail("t is not a finite number");
    t.rows.push_back(fields);
  }
  return t;
}

TelemetryTable read_telemetry_csv(const std::filesystem::path& file) {
  return parse_telemetry_csv(io::read_text_file(file, limits::kMaxTelemetryFileBytes),
                             file.string());
}

std::vector<ColumnDiff> diff_telemetry(
    const TelemetryTable& ref, const TelemetryTable& run,
    const std::vector<std::pair<std::string, double>>& tolerances, double default_tolerance,
    const std::vector<std::string>& ignore) {
  if (ref.rows.size() != run.rows.size())
    throw InputError(run.file, "rows",
                     std::to_string(run.rows.size()) + " rows, the reference " + ref.file +
                         " has " + std::to_string(ref.rows.size()));
  const auto t_ref = ref.numbers("t"), t_run = run.numbers("t");
  for (std::size_t i = 0; i < t_ref.size(); ++i)
    if (t_ref[i] != t_run[i])
      throw InputError(run.file, "t",
                       "row " + std::to_string(i + 1) + " is at t = " + std::to_string(t_run[i]) +
                           ", the reference's at " + std::to_string(t_ref[i]));
  std::vector<ColumnDiff> out;
  for (const std::string& col : ref.columns) {
    if (col == "t" || std::find(ignore.begin(), ignore.end(), col) != ignore.end()) continue;
    ColumnDiff d;
    d.column = col;
    d.tolerance = default_tolerance;
    for (const auto& [name, tol] : tolerances)
      if (name == col) d.tolerance = tol;
    const int j = run.index(col);
    if (j < 0) {
      d.moved = true;
      d.note = "missing in " + run.file;
      out.push_back(d);
      continue;
    }
    const int i = ref.index(col);
    bool first = true;
    for (std::size_t r = 0; r < ref.rows.size(); ++r) {
      const std::string &a = ref.rows[r][std::size_t(i)], &b = run.rows[r][std::size_t(j)];
      if (a == b) continue;
      double x, y, diff;
      if (read_number(a, x) && read_number(b, y)) {
        diff = std::fabs(x - y);
        if (std::isnan(diff)) diff = std::numeric_limits<double>::infinity();
      } else {
        diff = std::numeric_limits<double>::infinity();
        if (d.note.empty()) d.note = "'" + a + "' became '" + b + "'";
      }
      if (diff > d.tolerance && !d.moved) {
        d.moved = true;
        d.first_t = t_ref[r];
      }
      if (first || diff > d.max_abs_diff) {  // where the largest difference first shows
        d.max_abs_diff = diff;
        d.at_t = t_ref[r];
        first = false;
      }
    }
    d.moved = d.max_abs_diff > d.tolerance;
    out.push_back(d);
  }
  return out;
}

}  // namespace singletrack
