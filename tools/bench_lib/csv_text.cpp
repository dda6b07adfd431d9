#include "csv_text.h"

#include <cctype>
#include <charconv>
#include <cstdio>

namespace lesplan::bench {
namespace {

/// Reads CSV records one at a time, counting lines.
class CsvReader {
 public:
  CsvReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  /// The next record, or false at the end of the text.
  bool next(CsvRecord& record) {
    while (pos_ < text_.size() && atLineBreak()) skipLineBreak();
    if (pos_ >= text_.size()) return false;
    record.line = line_;
    record.fields.clear();
    for (;;) {
      record.fields.push_back(field());
      if (pos_ >= text_.size()) return true;
      if (atLineBreak()) {
        skipLineBreak();
        return true;
      }
      ++pos_;  // the comma
    }
  }

 private:
  [[nodiscard]] bool atLineBreak() const { return text_[pos_] == '\n' || text_[pos_] == '\r'; }
  void skipLineBreak() {
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    ++line_;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(file_ + ":" + std::to_string(line_) + ": " + what);
  }

  /// A field up to (not including) the comma or line break after it.
  std::string field() {
    if (pos_ < text_.size() && text_[pos_] == '"') return quotedField();
    std::string out;
    while (pos_ < text_.size() && text_[pos_] != ',' && !atLineBreak()) {
      if (text_[pos_] == '"') fail("a double quote inside an unquoted field (quote the field)");
      out += text_[pos_++];
    }
    return out;
  }

  std::string quotedField() {
    const std::size_t startLine = line_;
    std::string out;
    ++pos_;
    for (;;) {
      if (pos_ >= text_.size()) {
        line_ = startLine;
        fail("a quoted field is not closed");
      }
      const char c = text_[pos_++];
      if (c == '"') {
        if (pos_ < text_.size() && text_[pos_] == '"') {
          out += '"';
          ++pos_;
          continue;
        }
        break;
      }
      if (c == '\n') ++line_;
      out += c;
    }
    if (pos_ < text_.size() && text_[pos_] != ',' && !atLineBreak()) {
      fail("text after the closing quote of a field");
    }
    return out;
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

/// Whether `text` reads back as itself as a plain YAML scalar (yamlScalar's rule).
bool isPlainWord(std::string_view text) {
  if (text.empty() ||
      !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_' || text[0] == '/')) {
    return false;
  }
  for (const char c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        std::string_view("_./-").find(c) == std::string_view::npos) {
      return false;
    }
  }
  std::string lower;
  for (const char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"null", "true", "false", "yes", "no", "on", "off", "y", "n"}) {
    if (lower == word) return false;
  }
  return true;
}

}  // namespace

std::string oneLine(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f') c = ' ';
  }
  return out;
}

std::string markdownCell(std::string_view text) {
  std::string out;
  for (const char c : oneLine(text)) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string csvQuoted(std::string_view field) {
  std::string out = "\"";
  for (const char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvField(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
  return csvQuoted(field);
}

std::string csvRecord(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csvField(fields[i]);
  return out + "\n";
}

void appendCoordinates(std::string& s, ConstStateRef x, const char* separator) {
  char buf[32];
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (i) s += separator;
    // The characters of printf's %.17g (the standard defines to_chars with a precision so).
    s.append(buf, std::to_chars(buf, buf + sizeof buf, x[i], std::chars_format::general, 17).ptr);
  }
}

std::string pathCsv(const std::vector<std::string>& names, const std::vector<State>& path) {
  std::string csv = csvRecord(names);
  for (const State& x : path) {
    appendCoordinates(csv, x);
    csv += "\n";
  }
  return csv;
}

std::string yamlQuoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string yamlScalar(std::string_view text) {
  return isPlainWord(text) ? std::string(text) : yamlQuoted(text);
}

std::string yamlList(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + yamlScalar(names[i]);
  return out + "]";
}

std::vector<CsvRecord> parseCsv(std::string_view text, const std::string& file) {
  std::vector<CsvRecord> records;
  CsvReader reader(text, file);
  CsvRecord r;
  while (reader.next(r)) records.push_back(r);
  return records;
}

}  // namespace lesplan::bench
