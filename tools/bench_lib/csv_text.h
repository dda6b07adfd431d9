#pragma once
/// @file csv_text.h
/// CSV as RFC 4180 defines it: the fields the tools write, and the reader of `lesplan validate`.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lesplan::bench {

/// `field` as one CSV field: as it is, or, when it holds a comma, a double quote, CR or LF,
/// between double quotes with each double quote doubled (RFC 4180, 2.6 and 2.7).
[[nodiscard]] std::string csvField(std::string_view field);

/// `field` between double quotes, each double quote doubled, whatever it holds.
[[nodiscard]] std::string csvQuoted(std::string_view field);

/// One record of a CSV text: its fields and the line it starts on (1-based).
struct CsvRecord {
  std::size_t line = 0;
  std::vector<std::string> fields;
};

/// The records of `text` (RFC 4180: fields separated by commas, records by LF or CRLF, a
/// quoted field may hold commas, doubled quotes and line breaks). Lines that are empty (no
/// field at all) are skipped. Throws Error "<file>:<line>: ..." for a quoted field that is not
/// closed, a character after a closing quote other than a comma or a line break, or a double
/// quote inside an unquoted field.
[[nodiscard]] std::vector<CsvRecord> parseCsv(std::string_view text, const std::string& file);

}  // namespace lesplan::bench
