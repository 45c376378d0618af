// Reading telemetry CSV back (golden traces, diffs, plots): the header's columns and each row's
// fields; numeric columns as doubles.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace singletrack {

struct TelemetryTable {
  std::string file;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // every row has columns.size() fields

  // Index of a column, or -1.
  int index(const std::string& column) const;
  // A column's values as numbers (NaN where a field is not one). Throws InputError if absent.
  std::vector<double> numbers(const std::string& column) const;
  // Whether every field of the column reads as a number (an empty table: true).
  bool numeric(const std::string& column) const;
};

// Throws InputError(file, "line N", reason) for a file that is not telemetry CSV.
TelemetryTable read_telemetry_csv(const std::filesystem::path& file);
TelemetryTable parse_telemetry_csv(const std::string& text, const std::string& name);

// How one column of a run differs from a reference run.
struct ColumnDiff {
  std::string column;
  double max_abs_diff = 0;  // largest |a - b| (numbers) or 1 where texts differ
  double at_t = 0;          // where (the t column), the first such row
  double first_t = 0;       // the first row beyond the tolerance (when it moved)
  double tolerance = 0;
  bool moved = false;  // max_abs_diff > tolerance, or a text field differs, or missing
  std::string note;    // "missing in ...", "texts differ", ...
};

// Compares `run` to `reference` row by row (the same t values are required): every column of
// the reference, numbers within their tolerance (`tolerances` by name, else
// `default_tolerance`), texts exactly. Columns listed in `ignore` are skipped. Throws
// InputError when the two cannot be compared (no t column, other row counts or times).
std::vector<ColumnDiff> diff_telemetry(
    const TelemetryTable& reference, const TelemetryTable& run,
    const std::vector<std::pair<std::string, double>>& tolerances, double default_tolerance,
    const std::vector<std::string>& ignore = {});

}  // namespace singletrack
