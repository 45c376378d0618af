// Text that always reads back (singletrack/text_format.hpp): TOML strings through toml++, CSV
// fields by RFC 4180, one-line header values by backslash escapes -- and the files written with
// them (telemetry, batch results) read back by their readers, for names holding quotes,
// backslashes, commas, line breaks, tabs and non-ASCII letters.
#include "singletrack/text_format.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "singletrack/batch.hpp"
#include "singletrack/error.hpp"
#include "singletrack/telemetry.hpp"
#include "singletrack/telemetry_csv.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack::io {
namespace {

const std::vector<std::string> kHostile = {
    "plain",
    "",
    "my \"quoted\" track",
    "back\\slash \\n not a line break",
    "comma, and \"quote\"",
    "two\nlines\r\nand CRLF",
    "tab\there",
    "single 'quotes' '''",
    "Zürich, Øre, 東京",
    "\"",
    ",",
    "\x01 control",
};

TEST(TextFormat, TomlStringsReadBack) {
  for (const std::string& s : kHostile) {
    const std::string text = "name = " + toml_string(s) + "\n";
    EXPECT_EQ(text.find('\n'), text.size() - 1) << s << ": one line";
    const toml::table doc = parse_toml_text(text, "t.toml");
    EXPECT_EQ(TableReader(doc, "t.toml").string("name"), s) << text;
  }
  EXPECT_EQ(toml_string("a \"b\""), "\"a \\\"b\\\"\"");
  EXPECT_EQ(toml_string("Zürich"), "\"Zürich\"");  // UTF-8 kept as it is
}

TEST(TextFormat, CsvFieldsReadBackAsTheyWent) {
  const std::vector<std::string> record(kHostile.begin(), kHostile.end());
  const std::string text = csv_record(record) + "\n" + csv_record({"last", "x"});  // no final LF
  const std::vector<CsvRecord> back = csv_records(text, "f.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].fields, record);
  EXPECT_EQ(back[0].line, 1u);
  EXPECT_EQ(back[1].fields, (std::vector<std::string>{"last", "x"}));
  EXPECT_EQ(back[1].line, 4u);  // the first record's two quoted line breaks counted
  EXPECT_EQ(csv_field("plain"), "plain");  // quoted only where it must be
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_records("a,b\r\nc,d\r\n", "f").size(), 2u);
}

TEST(TextFormat, MalformedCsvNamesTheLine) {
  for (const auto& [text, line] : std::vector<std::pair<std::string, std::string>>{
           {"a,b\n\"open,c\n", "line 3"}, {"a,\"b\"c\n", "line 1"}, {"x\ny,\"z\"!\n", "line 2"}}) {
    try {
      csv_records(text, "f.csv");
      ADD_FAILURE() << text << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "f.csv");
      EXPECT_EQ(e.key(), line) << text;
    }
  }
}

TEST(TextFormat, LineValuesReadBack) {
  for (const std::string& s : kHostile) {
    const std::string line = escape_line(s);
    EXPECT_EQ(line.find_first_of("\r\n"), std::string::npos) << s;
    EXPECT_EQ(unescape_line(line, "f", "k"), s);
  }
  EXPECT_THROW(unescape_line("a\\q", "f", "k"), InputError);
  EXPECT_THROW(unescape_line("a\\", "f", "k"), InputError);
}

// The telemetry's text fields (a surface's name, the events) and the batch's error messages come
// back from their files as they were.
TEST(TextFormat, TelemetryAndResultsTablesReadBack) {
  std::ostringstream csv;
  CsvTelemetry sink(csv);
  sink.begin({"t", "x", "surface", "event"});
  for (std::size_t i = 0; i < kHostile.size(); ++i) {
    TelemetryRow row;
    row.values = {0.1 * double(i), 1.5};
    row.texts = {kHostile[i]};
    row.events = kHostile[kHostile.size() - 1 - i];
    sink.row(row);
  }
  const TelemetryTable t = parse_telemetry_csv(csv.str(), "run.csv");
  ASSERT_EQ(t.rows.size(), kHostile.size());
  for (std::size_t i = 0; i < kHostile.size(); ++i) {
    EXPECT_EQ(t.rows[i][2], kHostile[i]);
    EXPECT_EQ(t.rows[i][3], kHostile[kHostile.size() - 1 - i]);
  }

  std::vector<BatchResult> results(2);
  results[0].exit_code = 2;
  results[0].error = "scenario \"a, b\".toml: key 'x'\nsecond line";
  results[1].exit_code = 0;
  std::ostringstream table;
  write_results_table(table, {}, {}, {"run \"one\", first", "two"}, results);
  const std::vector<CsvRecord> rows = csv_records(table.str(), "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  const std::size_t columns = rows[0].fields.size();
  EXPECT_EQ(rows[1].fields.size(), columns);
  EXPECT_EQ(rows[2].fields.size(), columns);
  EXPECT_EQ(rows[1].fields.front(), "run \"one\", first");
  EXPECT_EQ(rows[1].fields.back(), results[0].error);
  EXPECT_EQ(rows[0].fields.back(), "error");
}

}  // namespace
}  // namespace singletrack::io
