#include "lesplan/robot/point_cloud_file.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "lesplan/core/text_file.h"
#include "lesplan/core/types.h"

namespace lesplan {
namespace {

/// Collects the points of one file, checking each; errors are "point cloud file '<f>', <where>:".
class CloudBuilder final {
 public:
  CloudBuilder(std::string path, std::optional<double> defaultRadius)
      : path_(std::move(path)), defaultRadius_(defaultRadius) {}

  [[noreturn]] void fail(const std::string& where, const std::string& message) const {
    throw Error("point cloud file '" + path_ + "'" + (where.empty() ? "" : ", " + where) + ": " +
                message);
  }

  /// Appends p with radius r (the default when nullopt); `where()` locates it for messages.
  template <class Where>
  void add(const Eigen::Vector3d& p, std::optional<double> r, Where&& where) {
    if (!p.allFinite()) fail(where(), "non-finite coordinate");
    if (!r) r = defaultRadius_;
    if (!r) fail(where(), "the point has no radius and the scene entry gives no 'radius'");
    if (!std::isfinite(*r)) fail(where(), "non-finite radius");
    if (!(*r > 0)) fail(where(), "radius must be > 0");
    if (cloud_.points.size() >= kMaxCloudPoints) fail(where(), tooManyPoints());
    cloud_.points.push_back(p);
    cloud_.radii.push_back(*r);
  }

  PointCloud take() { return std::move(cloud_); }

  [[nodiscard]] static std::string tooManyPoints() {
    return "more than the " + std::to_string(kMaxCloudPoints) + " points a point cloud may have";
  }

 private:
  std::string path_;
  std::optional<double> defaultRadius_;
  PointCloud cloud_;
};

/// The number a token spells (decimal or scientific, optional sign, "nan" and "inf" included).
std::optional<double> parseNumber(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return v;
}

/// "'text'" (built by appending: GCC 12 warns falsely on "'" + std::string).
std::string quoted(std::string_view text) {
  std::string s(1, '\'');
  s.append(text);
  s.push_back('\'');
  return s;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

/// `.xyz` / `.txt`: 3 or 4 numbers a line, `#` comments.
void readText(std::string_view text, CloudBuilder& out) {
  int lineNo = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNo;
    line = line.substr(0, line.find('#'));
    const auto words = splitWords(line);
    if (words.empty()) continue;
    const std::string where = "line " + std::to_string(lineNo);
    if (words.size() != 3 && words.size() != 4) {
      out.fail(where, "expected 3 or 4 numbers (x y z [radius]), got " +
                          std::to_string(words.size()) + " fields");
    }
    double v[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < words.size(); ++k) {
      const auto n = parseNumber(words[k]);
      if (!n) out.fail(where, quoted(words[k]) + " is not a number");
      v[k] = *n;
    }
    out.add({v[0], v[1], v[2]}, words.size() == 4 ? std::optional<double>(v[3]) : std::nullopt,
            [&] { return where; });
  }
}

// ---- PLY ----

enum class Kind { kSigned, kUnsigned, kFloat };
struct ScalarType {
  int size = 0;
  Kind kind = Kind::kFloat;
};

std::optional<ScalarType> scalarType(std::string_view name) {
  if (name == "char" || name == "int8") return ScalarType{1, Kind::kSigned};
  if (name == "uchar" || name == "uint8") return ScalarType{1, Kind::kUnsigned};
  if (name == "short" || name == "int16") return ScalarType{2, Kind::kSigned};
  if (name == "ushort" || name == "uint16") return ScalarType{2, Kind::kUnsigned};
  if (name == "int" || name == "int32") return ScalarType{4, Kind::kSigned};
  if (name == "uint" || name == "uint32") return ScalarType{4, Kind::kUnsigned};
  if (name == "float" || name == "float32") return ScalarType{4, Kind::kFloat};
  if (name == "double" || name == "float64") return ScalarType{8, Kind::kFloat};
  return std::nullopt;
}

struct PlyProperty {
  std::string name;
  ScalarType type;                  ///< the value's (a list's items') type
  std::optional<ScalarType> count;  ///< a list's count type; nullopt for a scalar
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  bool binary = false;
  std::vector<PlyElement> elements;
  std::size_t dataOffset = 0;  ///< the first byte after "end_header\n"
  int dataLine = 0;            ///< the 1-based line of dataOffset
};

/// Parses one header line (split into words) into `h`.
void parseHeaderLine(const std::vector<std::string_view>& w, PlyHeader& h, const std::string& where,
                     const CloudBuilder& out) {
  if (w[0] == "comment" || w[0] == "obj_info") return;
  if (w[0] == "format") {
    if (w.size() != 3 || w[2] != "1.0") out.fail(where, "expected 'format <type> 1.0'");
    if (w[1] == "ascii") {
      h.binary = false;
    } else if (w[1] == "binary_little_endian") {
      h.binary = true;
    } else {
      out.fail(where, "unsupported PLY format " + quoted(w[1]) +
                          " (supported: ascii, binary_little_endian)");
    }
  } else if (w[0] == "element") {
    const auto n = w.size() == 3 ? parseNumber(w[2]) : std::nullopt;
    if (!n || *n < 0 || *n != std::floor(*n) || *n > 1e15) {
      out.fail(where, "expected 'element <name> <count>'");
    }
    h.elements.push_back({std::string(w[1]), static_cast<std::uint64_t>(*n), {}});
  } else if (w[0] == "property") {
    if (h.elements.empty()) out.fail(where, "property before any element");
    const bool list = w.size() == 5 && w[1] == "list";
    if (w.size() != 3 && !list) out.fail(where, "expected 'property <type> <name>'");
    const auto type = scalarType(w[list ? 3 : 1]);
    const auto count = list ? scalarType(w[2]) : std::nullopt;
    if (!type || (list && (!count || count->kind == Kind::kFloat))) {
      out.fail(where, "unknown property type");
    }
    h.elements.back().properties.push_back({std::string(w.back()), *type, count});
  } else {
    out.fail(where, "unknown header keyword " + quoted(w[0]));
  }
}

PlyHeader parsePlyHeader(std::string_view text, const CloudBuilder& out) {
  PlyHeader h;
  bool haveFormat = false;
  int lineNo = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) break;
    const auto words = splitWords(text.substr(pos, eol - pos));
    pos = eol + 1;
    const std::string where = "line " + std::to_string(++lineNo);
    if (lineNo == 1) {
      if (words.size() != 1 || words[0] != "ply") out.fail(where, "not a PLY file (no 'ply')");
      continue;
    }
    if (words.empty()) continue;
    if (words[0] == "end_header") {
      if (!haveFormat) out.fail(where, "no 'format' line in the header");
      h.dataOffset = pos;
      h.dataLine = lineNo + 1;
      return h;
    }
    haveFormat = haveFormat || words[0] == "format";
    parseHeaderLine(words, h, where, out);
  }
  out.fail("", "no 'end_header' line");
}

/// Where the vertex element's x, y, z and radius properties are.
struct VertexLayout {
  int x = -1, y = -1, z = -1, radius = -1;
};

VertexLayout vertexLayout(const PlyElement& e, const CloudBuilder& out) {
  VertexLayout v;
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    const PlyProperty& p = e.properties[i];
    int* slot = p.name == "x"        ? &v.x
                : p.name == "y"      ? &v.y
                : p.name == "z"      ? &v.z
                : p.name == "radius" ? &v.radius
                                     : nullptr;
    if (!slot) continue;
    if (p.count || p.type.kind != Kind::kFloat) {
      out.fail("", "vertex property '" + p.name + "' must be float or double");
    }
    *slot = static_cast<int>(i);
  }
  if (v.x < 0 || v.y < 0 || v.z < 0) out.fail("", "the vertex element lacks x, y or z");
  return v;
}

/// A cursor over binary little-endian data.
class BinaryCursor final {
 public:
  BinaryCursor(std::string_view data, std::size_t pos) : data_(data), pos_(pos) {}
  /// Reads one value of type t; false when the data ends first.
  bool read(ScalarType t, double& v) {
    if (data_.size() - pos_ < static_cast<std::size_t>(t.size)) return false;
    std::uint64_t bits = 0;
    for (int k = 0; k < t.size; ++k) {
      bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[pos_ + k])) << (8 * k);
    }
    pos_ += static_cast<std::size_t>(t.size);
    if (t.kind == Kind::kFloat) {
      v = t.size == 4 ? std::bit_cast<float>(static_cast<std::uint32_t>(bits))
                      : std::bit_cast<double>(bits);
    } else if (t.kind == Kind::kUnsigned) {
      v = static_cast<double>(bits);
    } else {
      const int shift = 64 - 8 * t.size;  // sign-extend
      v = static_cast<double>(static_cast<std::int64_t>(bits << shift) >> shift);
    }
    return true;
  }
  bool skip(std::uint64_t bytes) {
    if (data_.size() - pos_ < bytes) return false;
    pos_ += bytes;
    return true;
  }

 private:
  std::string_view data_;
  std::size_t pos_;
};

/// A cursor over whitespace-separated ASCII tokens that tracks the line.
class TextCursor final {
 public:
  TextCursor(std::string_view data, std::size_t pos, int line)
      : data_(data), pos_(pos), line_(line) {}
  /// The next token, or an empty view at the end of the data.
  std::string_view next() {
    while (pos_ < data_.size() && (isSpace(data_[pos_]) || data_[pos_] == '\n')) {
      if (data_[pos_++] == '\n') ++line_;
    }
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !isSpace(data_[pos_]) && data_[pos_] != '\n') ++pos_;
    return data_.substr(start, pos_ - start);
  }
  [[nodiscard]] int line() const { return line_; }

 private:
  std::string_view data_;
  std::size_t pos_;
  int line_;
};

/// Reads (or skips) every instance of every element up to and including the vertex element.
/// `Read(type, value)` reads one scalar, `Skip(type, n)` skips n scalars, `where(i)` locates
/// instance i of an element for messages.
template <class Read, class Skip, class Where>
void readPlyData(const PlyHeader& h, CloudBuilder& out, Read&& read, Skip&& skip, Where&& where) {
  for (const PlyElement& e : h.elements) {
    const bool vertex = e.name == "vertex";
    if (vertex && e.count > kMaxCloudPoints) out.fail("", CloudBuilder::tooManyPoints());
    const VertexLayout layout = vertex ? vertexLayout(e, out) : VertexLayout{};
    for (std::uint64_t i = 0; i < e.count; ++i) {
      double values[4] = {0, 0, 0, 0};
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        double v = 0;
        if (!read(p.count ? *p.count : p.type, v)) out.fail(where(e, i), "malformed or truncated");
        if (p.count && (v < 0 || v != std::floor(v) || !skip(p.type, v))) {
          out.fail(where(e, i), "malformed or truncated list '" + p.name + "'");
        }
        const int ik = static_cast<int>(k);
        if (vertex) {
          if (ik == layout.x) values[0] = v;
          if (ik == layout.y) values[1] = v;
          if (ik == layout.z) values[2] = v;
          if (ik == layout.radius) values[3] = v;
        }
      }
      if (vertex) {
        out.add({values[0], values[1], values[2]},
                layout.radius >= 0 ? std::optional<double>(values[3]) : std::nullopt,
                [&] { return where(e, i); });
      }
    }
    if (vertex) return;
  }
  out.fail("", "no 'vertex' element");
}

void readPly(std::string_view data, CloudBuilder& out) {
  const PlyHeader h = parsePlyHeader(data, out);
  auto instance = [](const PlyElement& e, std::uint64_t i) {
    return e.name + " " + std::to_string(i);
  };
  if (h.binary) {
    BinaryCursor c(data, h.dataOffset);
    readPlyData(
        h, out, [&](ScalarType t, double& v) { return c.read(t, v); },
        [&](ScalarType t, double n) {
          return c.skip(static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(t.size));
        },
        instance);
    return;
  }
  TextCursor c(data, h.dataOffset, h.dataLine);
  auto read = [&](ScalarType, double& v) {
    const auto n = parseNumber(c.next());
    if (n) v = *n;
    return n.has_value();
  };
  readPlyData(
      h, out, read,
      [&](ScalarType t, double n) {
        double ignored = 0;
        for (double k = 0; k < n; ++k) {
          if (!read(t, ignored)) return false;
        }
        return true;
      },
      [&](const PlyElement& e, std::uint64_t i) {
        return "line " + std::to_string(c.line()) + " (" + instance(e, i) + ")";
      });
}

}  // namespace

PointCloud readPointCloudFile(const std::string& path, std::optional<double> defaultRadius) {
  CloudBuilder out(path, defaultRadius);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext != ".xyz" && ext != ".txt" && ext != ".ply") {
    out.fail("", "unsupported format '" + ext + "' (supported: .xyz, .txt, .ply)");
  }
  const std::string data = readTextFile(path, "point cloud file");
  if (ext == ".ply") {
    readPly(data, out);
  } else {
    readText(data, out);
  }
  return out.take();
}

}  // namespace lesplan
