// Telemetry: one row of named columns every 1/output_hz, and the events of the run.
#pragma once

#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "singletrack/heightmap.hpp"

namespace singletrack {

struct Event {
  double t = 0.0;
  std::string type;  // "landing", "takeoff", ...
  double speed_mps = 0.0;
  Vec3d position;
  double time_s = std::numeric_limits<double>::quiet_NaN();  // a split, lap or finish time
};

struct TelemetryRow {
  std::vector<double> values;      // the numeric columns, in order
  std::vector<std::string> texts;  // then the text columns (e.g. surface)
  std::string events;              // then "event": ';'-separated events since the previous row
};

class TelemetrySink {
 public:
  virtual ~TelemetrySink() = default;
  // columns: every column name, "event" last.
  virtual void begin(const std::vector<std::string>& columns) = 0;
  virtual void row(const TelemetryRow& row) = 0;
};

// Writes CSV: a header row, then one line per row; numbers in shortest round-trip form, so the
// same run always gives the same bytes.
class CsvTelemetry : public TelemetrySink {
 public:
  explicit CsvTelemetry(std::ostream& out) : out_(out) {}
  void begin(const std::vector<std::string>& columns) override;
  void row(const TelemetryRow& row) override;

 private:
  std::ostream& out_;
};

// Keeps everything in memory (tests, tools).
class MemoryTelemetry : public TelemetrySink {
 public:
  void begin(const std::vector<std::string>& columns) override { columns_ = columns; }
  void row(const TelemetryRow& row) override { rows_.push_back(row); }

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<TelemetryRow>& rows() const { return rows_; }
  // Index of a column (throws std::out_of_range if absent) and its values over the run.
  std::size_t index(const std::string& column) const;
  std::vector<double> column(const std::string& name) const;
  std::vector<std::string> text_column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<TelemetryRow> rows_;
};

}  // namespace singletrack
