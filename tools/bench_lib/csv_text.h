#pragma once
/// @file csv_text.h
/// CSV as RFC 4180 defines it (the fields the tools write, and the reader of `lesplan
/// validate`), and the YAML scalars the tools write: user-supplied names (joints, links,
/// obstacles, experiments) hold commas, quotes or colons, which must not change the file's
/// structure.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan::bench {

/// `field` as one CSV field: as it is, or, when it holds a comma, a double quote, CR or LF,
/// between double quotes with each double quote doubled (RFC 4180, 2.6 and 2.7).
[[nodiscard]] std::string csvField(std::string_view field);

/// `field` between double quotes, each double quote doubled, whatever it holds.
[[nodiscard]] std::string csvQuoted(std::string_view field);

/// `fields` as one CSV record: csvField of each, joined by commas, ending in "\n".
[[nodiscard]] std::string csvRecord(const std::vector<std::string>& fields);

/// Appends the coordinates of x with 17 significant digits (they read back exactly), separated
/// by `separator`.
void appendCoordinates(std::string& s, ConstStateRef x, const char* separator = ",");

/// A path as CSV (path.csv): a header of the coordinates' `names`, then one state per row.
[[nodiscard]] std::string pathCsv(const std::vector<std::string>& names,
                                  const std::vector<State>& path);

/// `text` as a YAML double-quoted scalar: between double quotes, with backslash, double quote
/// and control characters escaped (\\, \", \n, \t, \r, \xNN), so that any name reads back as
/// itself, in block and in flow context.
[[nodiscard]] std::string yamlQuoted(std::string_view text);

/// `text` as a YAML scalar that reads back as the string `text`: as it is when it is a plain
/// word (a letter, '_' or '/', then letters, digits and "_./-"; not a word YAML reads as null
/// or a boolean, such as "null", "true" or "no"), else yamlQuoted(text).
[[nodiscard]] std::string yamlScalar(std::string_view text);

/// A YAML flow sequence of the yamlScalar of each name: [a, b, "c,d"].
[[nodiscard]] std::string yamlList(const std::vector<std::string>& names);

/// `text` as the text of one Markdown table cell: each '|' escaped ("\\|"), each CR, LF or other
/// control character a space, so that a name cannot end the cell or the row.
[[nodiscard]] std::string markdownCell(std::string_view text);

/// `text` on one line, for line-based formats (OMPL's benchmark log): each CR, LF or other
/// control character a space.
[[nodiscard]] std::string oneLine(std::string_view text);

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
