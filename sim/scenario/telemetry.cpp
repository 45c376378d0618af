#include "singletrack/telemetry.hpp"

#include <stdexcept>

#include "singletrack/number_format.hpp"
#include "singletrack/text_format.hpp"

namespace singletrack {

void CsvTelemetry::begin(const std::vector<std::string>& columns) {
  out_ << io::csv_record(columns) << '\n';
}

void CsvTelemetry::row(const TelemetryRow& row) {
  std::string line;
  for (double v : row.values) {
    line += io::format_double(v);
    line += ',';
  }
  // Text fields (a surface's name, the events) quoted where they must be (RFC 4180).
  for (const auto& t : row.texts) {
    line += io::csv_field(t);
    line += ',';
  }
  line += io::csv_field(row.events);
  line += '\n';
  out_ << line;
}

std::size_t MemoryTelemetry::index(const std::string& column) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == column) return i;
  throw std::out_of_range("no telemetry column '" + column + "'");
}

std::vector<std::string> MemoryTelemetry::text_column(const std::string& name) const {
  const std::size_t i = index(name);
  const std::size_t first_text = rows_.empty() ? 0 : rows_.front().values.size();
  std::vector<std::string> out;
  for (const auto& r : rows_) out.push_back(r.texts.at(i - first_text));
  return out;
}

std::vector<double> MemoryTelemetry::column(const std::string& name) const {
  const std::size_t i = index(name);
  std::vector<double> out;
  out.reserve(rows_.size());
  for (const auto& r : rows_) out.push_back(r.values.at(i));
  return out;
}

}  // namespace singletrack
