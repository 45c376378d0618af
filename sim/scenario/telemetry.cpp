#include "singletrack/telemetry.hpp"

#include <stdexcept>

#include "singletrack/number_format.hpp"

namespace singletrack {

void CsvTelemetry::begin(const std::vector<std::string>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
}

void CsvTelemetry::row(const TelemetryRow& row) {
  std::string line;
  for (double v : row.values) {
    line += io::format_double(v);
    line += ',';
  }
  for (const auto& t : row.texts) {
    line += t;
    line += ',';
  }
  line += row.events;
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
