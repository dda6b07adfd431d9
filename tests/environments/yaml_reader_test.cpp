// The YAML reader shared by every file format (lesplan/environments/yaml_reader.h).
#include "lesplan/environments/yaml_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace lesplan {
namespace {

/// The Error message of `f` (fails the test when nothing is thrown).
template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Error";
  return "";
}

TEST(YamlReader, UnknownKeyListsTheValidKeys) {
  const YAML::Node root = YAML::Load("width: 1\ncolour: red\n");
  const YamlReader reader("f.yaml");
  EXPECT_EQ(messageOf([&] {
              reader.checkKeys(root, "", {"width", "height"});
            }),
            "f.yaml:2: colour: unknown key (valid keys: width, height)");
  const YAML::Node nested = YAML::Load("cost:\n  widht: 1\n");
  EXPECT_EQ(messageOf([&] { reader.checkKeys(nested["cost"], "cost", {"width"}); }),
            "f.yaml:2: cost.widht: unknown key (valid keys: width); did you mean 'width'?");
  EXPECT_NO_THROW(reader.checkKeys(root, "", {"colour", "width"}));
  EXPECT_EQ(messageOf([&] { reader.checkKeys(YAML::Load("a: 1\na: 2\n"), "", {"a"}); }),
            "f.yaml:2: a: duplicate key (first on line 1)");
}

// Values echoed in messages are safe for a terminal: control and non-ASCII bytes become '?',
// long text is cut; a document that is not a map is named without its text.
TEST(YamlReader, EchoedValuesArePrintableAndShort) {
  EXPECT_EQ(YamlReader::describe(YAML::Load("\"a\\x1b[31mb\\u00e9\"")), "'a?[31mb??'");
  const std::string longText(200, 'x');
  EXPECT_EQ(YamlReader::describe(YAML::Load(longText)), "'" + std::string(60, 'x') + "...'");
  const YamlReader reader("f.txt");
  EXPECT_EQ(messageOf([&] {
              reader.requireDocumentMap(YAML::Load("some text\nof a file\n"), "planning scene");
            }),
            "f.txt: not a planning scene: the file is not a YAML mapping (it holds a scalar)");
  EXPECT_EQ(messageOf([&] { reader.requireDocumentMap(YAML::Load("[1, 2]"), "scene"); }),
            "f.txt: not a scene: the file is not a YAML mapping (it holds a list)");
  EXPECT_NO_THROW(reader.requireDocumentMap(YAML::Load("a: 1"), "scene"));
}

TEST(YamlReader, WrongTypeNamesKeyAndLine) {
  const YAML::Node root = YAML::Load("eta: 0.5\nstart: fast\nflag: maybe\nn: 2.5\n");
  const YamlReader reader("dir/f.yaml");
  EXPECT_EQ(messageOf([&] { (void)reader.readDouble(root["start"], "start"); }),
            "dir/f.yaml:2: start: expected a number, got 'fast'");
  EXPECT_EQ(messageOf([&] { (void)reader.readBool(root["flag"], "flag"); }),
            "dir/f.yaml:3: flag: expected true or false, got 'maybe'");
  EXPECT_EQ(messageOf([&] { (void)reader.readInt(root["n"], "n"); }),
            "dir/f.yaml:4: n: expected an integer, got '2.5'");
  EXPECT_EQ(messageOf([&] { (void)reader.readVector(root["eta"], "eta", 2); }),
            "dir/f.yaml:1: eta: expected a list of 2 numbers, got '0.5'");
  const YamlReader quoted("x.yaml", YamlReader::KeyStyle::kQuoted);
  EXPECT_EQ(messageOf([&] { (void)quoted.readString(root["missing"], "missing"); }),
            "x.yaml: key 'missing': missing key");
  EXPECT_EQ(messageOf([&] { (void)quoted.readDouble(root["start"], "start"); }),
            "x.yaml:2: key 'start': expected a number, got 'fast'");
  // Without a source the caller prefixes the file: "<key>: <problem>".
  EXPECT_EQ(messageOf([&] { (void)YamlReader().readScalar(YAML::Load("[1]"), "urdf"); }),
            "urdf: expected a scalar value, got a list");
}

TEST(YamlReader, RequiredAndOptionalKeys) {
  const YAML::Node root = YAML::Load("bounds:\n  lower: [0, 1]\n");
  const YamlReader reader("f.yaml");
  EXPECT_TRUE(YamlReader::has(root, "bounds"));
  EXPECT_FALSE(YamlReader::has(root, "eta"));
  const YAML::Node bounds = reader.require(root, "", "bounds");
  EXPECT_EQ(reader.readVector(reader.require(bounds, "bounds", "lower"), "bounds.lower", 2),
            (State(2) << 0.0, 1.0).finished());
  EXPECT_EQ(messageOf([&] { (void)reader.require(bounds, "bounds", "upper"); }),
            "f.yaml:2: bounds.upper: missing key in bounds");
}

TEST(YamlReader, TypedValues) {
  const YAML::Node root = YAML::Load("a: 1.5\nb: -3\nc: true\nd: text\ne: [1, 2, 3]\nf: .inf\n");
  const YamlReader reader("f.yaml");
  EXPECT_EQ(reader.readDouble(root["a"], "a"), 1.5);
  EXPECT_EQ(reader.readInt(root["b"], "b"), -3);
  EXPECT_TRUE(reader.readBool(root["c"], "c"));
  EXPECT_EQ(reader.readString(root["d"], "d"), "text");
  EXPECT_EQ(reader.readVector(root["e"], "e").size(), 3);
  EXPECT_EQ(messageOf([&] { (void)reader.readDouble(root["f"], "f"); }),
            "f.yaml:6: f: expected a finite number, got '.inf'");
  EXPECT_EQ(YamlReader::toInteger(YAML::Load("+7")), 7);
  EXPECT_EQ(YamlReader::toInteger(YAML::Load("7x")), std::nullopt);
  EXPECT_EQ(YamlReader::toNumber(YAML::Load(".nan")), std::nullopt);
}

}  // namespace
}  // namespace lesplan
