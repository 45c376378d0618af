#include "singletrack/text_format.hpp"

#include <toml++/toml.h>

#include <sstream>

#include "singletrack/error.hpp"

namespace singletrack::io {

std::string toml_string(std::string_view s) {
  // Always a one-line basic string ("..."), UTF-8 kept as it is: what a person edits by hand.
  const toml::value<std::string> v{std::string(s)};
  std::ostringstream out;
  out << toml::toml_formatter(v, toml::format_flags::allow_unicode_strings);
  return out.str();
}

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out += '"';
}

std::string csv_record(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csv_field(fields[i]);
  }
  return out;
}

std::vector<CsvRecord> csv_records(std::string_view text, const std::string& name) {
  std::vector<CsvRecord> records;
  CsvRecord record;
  std::string field;
  std::size_t line = 1, i = 0;
  bool quoted = false, any = false;  // any: the record has begun
  record.line = line;
  const auto end_field = [&] {
    record.fields.push_back(std::move(field));
    field.clear();
  };
  const auto end_record = [&] {
    end_field();
    records.push_back(std::move(record));
    record = CsvRecord{};
    record.line = line + 1;  // the line end is counted after this
    any = false;
  };
  while (i < text.size()) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          i += 2;
          continue;
        }
        quoted = false;
        ++i;
        // After the closing quote: a separator, a line end, or the end.
        if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
          throw InputError(name, "line " + std::to_string(line),
                           "text after a field's closing quote");
        continue;
      }
      if (c == '\n') ++line;
      field += c;
      ++i;
      continue;
    }
    any = true;
    if (c == '"' && field.empty()) {
      quoted = true;
      ++i;
    } else if (c == ',') {
      end_field();
      ++i;
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      end_record();
      i += 2;
      ++line;
    } else if (c == '\n') {
      end_record();
      ++i;
      ++line;
    } else {
      field += c;
      ++i;
    }
  }
  if (quoted)
    throw InputError(name, "line " + std::to_string(line), "a quoted field is not closed");
  if (any) end_record();
  return records;
}

std::string escape_line(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else
      out += c;
  }
  return out;
}

std::string unescape_line(std::string_view s, const std::string& name, const std::string& key) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    if (++i == s.size()) throw InputError(name, key, "a backslash ends the value");
    if (s[i] == '\\')
      out += '\\';
    else if (s[i] == 'n')
      out += '\n';
    else if (s[i] == 'r')
      out += '\r';
    else
      throw InputError(name, key, std::string("unknown escape \\") + s[i]);
  }
  return out;
}

}  // namespace singletrack::io
