// Text that always reads back: every string Singletrack writes into a file goes through one of
// these, so that a name holding quotes, backslashes, commas, line breaks or non-ASCII letters
// comes back from the file as it went in.
//   TOML: a basic string, quoted and escaped by toml++ (TOML 1.0 sec. "String").
//   CSV:  RFC 4180 -- a field holding a comma, a double quote or a line break is quoted, its
//         quotes doubled; the reader takes quoted fields across line breaks.
//   Line: one line of a line-based header (the replay's): backslash escapes for \, CR and LF.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace singletrack::io {

// A TOML basic string literal, quotes included: toml_string("a \"b\"") is "a \"b\"".
std::string toml_string(std::string_view s);

// One CSV field, quoted only when it must be.
std::string csv_field(std::string_view s);
// A CSV record of fields, without the line break.
std::string csv_record(const std::vector<std::string>& fields);

// One record of a CSV file: its fields and the line it begins on (1-based).
struct CsvRecord {
  std::vector<std::string> fields;
  std::size_t line = 0;
};
// Splits CSV text into records (RFC 4180; LF or CRLF line ends; a last line without one; a blank
// line is a record of one empty field). Throws InputError(name, "line N", why) for a quote left
// open or text after a closing quote.
std::vector<CsvRecord> csv_records(std::string_view text, const std::string& name);

// A value on one line and back: escape_line("a\nb") is "a\\nb".
std::string escape_line(std::string_view s);
// Undoes escape_line; throws InputError(name, key, why) for an unknown or cut-off escape.
std::string unescape_line(std::string_view s, const std::string& name, const std::string& key);

}  // namespace singletrack::io
