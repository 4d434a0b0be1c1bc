#include "scenes/yaml_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenes/input_error.h"
#include "test_support.h"

namespace etasim {
namespace {

TEST(YamlMap, UnknownKeyNamesFileLineKeyPathAndAllowedKeys) {
  const std::string text =
      "name: x\n"          // 1
      "world:\n"           // 2
      "  corridor:\n"      // 3
      "    length: 20\n"   // 4
      "    lenght: 30\n";  // 5
  YamlMap root = YamlMap::LoadString(text, "test.yaml");
  root.String("name", "");
  YamlMap world = root.Map("world");
  YamlMap corridor = world.Map("corridor");
  EXPECT_EQ(corridor.Number("length", 1.0), 20.0);
  EXPECT_EQ(corridor.Number("width", 2.5), 2.5);  // absent: the default, and now an allowed key
  const std::string msg = InputErrorOf([&] { corridor.Finish(); });
  EXPECT_EQ(msg, "test.yaml:5: world.corridor.lenght: unknown key (allowed: length, width)");
  // The enclosing maps read everything they have.
  world.Finish();
  root.Finish();
}

TEST(YamlMap, UnknownKeyInAMapThatReadNothingSaysNone) {
  YamlMap root = YamlMap::LoadString("a: 1\n", "t.yaml");
  EXPECT_EQ(InputErrorOf([&] { root.Finish(); }), "t.yaml:1: a: unknown key (allowed: none)");
}

TEST(YamlMap, LineOfKeysIsOneBased) {
  YamlMap root = YamlMap::LoadString("# comment\n\na: 1\nb:\n  c: 2\n", "t.yaml");
  EXPECT_EQ(root.LineOf("a"), 3);
  EXPECT_EQ(root.LineOf("b"), 4);
  YamlMap b = root.Map("b");
  EXPECT_EQ(b.LineOf("c"), 5);
  EXPECT_EQ(b.line(), 5);
  EXPECT_EQ(b.path(), "b");
}

TEST(YamlMap, WrongTypeNamesKeyAndValue) {
  YamlMap root = YamlMap::LoadString("x: 1\nlength: long\n", "t.yaml");
  EXPECT_EQ(InputErrorOf([&] { root.Number("length", 1.0, Range::Between(2, 500)); }),
            "t.yaml:2: length: 'long' is not a number (allowed 2..500)");
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.Integer("length", 1); }),
                       "t.yaml:2: length: 'long' is not an integer"));
}

TEST(YamlMap, ListWhereANumberIsExpected) {
  YamlMap root = YamlMap::LoadString("length: [1, 2]\n", "t.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.Number("length", 1.0); }),
                       "t.yaml:1: length: a list of 2 is not a number"));
}

TEST(YamlMap, OutOfRangeIsRejectedWithTheRange) {
  YamlMap root = YamlMap::LoadString("a: 5\nb: 0\nc: -1\nd: 1\n", "t.yaml");
  EXPECT_EQ(InputErrorOf([&] { root.Number("a", 0, Range::Between(0, 1)); }),
            "t.yaml:1: a: '5' is out of range (allowed 0..1)");
  EXPECT_EQ(InputErrorOf([&] { root.Number("b", 1, Range::Positive()); }),
            "t.yaml:2: b: '0' is out of range (allowed > 0)");
  EXPECT_EQ(InputErrorOf([&] { root.Number("c", 1, Range::AtLeast(0)); }),
            "t.yaml:3: c: '-1' is out of range (allowed >= 0)");
  // The bounds themselves are allowed.
  EXPECT_EQ(root.Number("d", 0, Range::Between(0, 1)), 1.0);
}

TEST(YamlMap, NanAndInfinityAreRejected) {
  YamlMap root = YamlMap::LoadString("a: .nan\nb: .inf\nc: -.inf\nd: [1, .nan]\n", "t.yaml");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { root.Number("a", 0); }), "t.yaml:1: a: '.nan' is not finite"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { root.Number("b", 0); }), "t.yaml:2: b: '.inf' is not finite"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { root.Number("c", 0); }), "t.yaml:3: c: '-.inf' is not finite"));
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         root.Vector<2>("d", {0, 0});
                       }),
                       "t.yaml:4: d: '.nan' is not finite"));
}

TEST(YamlMap, DuplicateKeyNamesBothLines) {
  const std::string text =
      "world:\n"            // 1
      "  corridor:\n"       // 2
      "    length: 30\n"    // 3
      "    length: abc\n";  // 4
  EXPECT_EQ(InputErrorOf([&] { YamlMap::LoadString(text, "t.yaml"); }),
            "t.yaml:4: world.corridor.length: duplicate key (first on line 3; allowed: each key "
            "once)");
  // Two sections of the same name, with other keys between them.
  EXPECT_TRUE(Contains(InputErrorOf([] {
                         YamlMap::LoadString("world: {}\nseed: 1\nworld:\n  corridor: {}\n",
                                             "w.yaml");
                       }),
                       "w.yaml:3: world: duplicate key (first on line 1;"));
  // In a flow mapping inside a list, and with a quoted spelling of the same key.
  EXPECT_TRUE(Contains(InputErrorOf([] {
                         YamlMap::LoadString("items:\n  - {a: 1}\n  - {a: 1, \"a\": 2}\n",
                                             "l.yaml");
                       }),
                       "l.yaml:3: items[1].a: duplicate key (first on line 3;"));
}

TEST(YamlMap, SameKeyInDifferentMapsAndAliasesAreFine) {
  YamlMap root = YamlMap::LoadString("a: {x: 1}\nb: {x: 2}\nc: &n 3\nd: *n\n", "t.yaml");
  EXPECT_EQ(root.Map("a").Number("x", 0), 1.0);
  EXPECT_EQ(root.Map("b").Number("x", 0), 2.0);
  EXPECT_EQ(root.Number("d", 0), 3.0);
}

TEST(YamlMap, SecondDocumentIsAnError) {
  EXPECT_EQ(InputErrorOf([] { YamlMap::LoadString("a: 1\n---\nb: 2\n", "t.yaml"); }),
            "t.yaml:2: a second YAML document starts here (allowed: one document per file)");
  EXPECT_TRUE(
      Contains(InputErrorOf([] { YamlMap::LoadString("a: 1\n---\n", "e.yaml"); }), "e.yaml:"));
  // One document, with its optional start and end markers, is fine.
  EXPECT_EQ(YamlMap::LoadString("---\na: 1\n...\n", "t.yaml").Number("a", 0), 1.0);
}

TEST(YamlMap, ExplicitTagsAreErrors) {
  EXPECT_EQ(InputErrorOf([] { YamlMap::LoadString("x: 1\na: !!int 5.5\n", "t.yaml"); }),
            "t.yaml:2: a: tag '!!int' is not supported (allowed: untagged values)");
  EXPECT_TRUE(Contains(InputErrorOf([] { YamlMap::LoadString("s:\n  b: !secret x\n", "t.yaml"); }),
                       "t.yaml:2: s.b: tag '!secret' is not supported"));
  EXPECT_TRUE(Contains(InputErrorOf([] { YamlMap::LoadString("e: [1, !!float 2]\n", "t.yaml"); }),
                       "t.yaml:1: e[1]: tag '!!float' is not supported"));
  EXPECT_TRUE(Contains(InputErrorOf([] { YamlMap::LoadString("m: !!map {x: 1}\n", "t.yaml"); }),
                       "t.yaml:1: m: tag '!!map' is not supported"));
  EXPECT_TRUE(Contains(InputErrorOf([] { YamlMap::LoadString("!!str k: 1\n", "t.yaml"); }),
                       "t.yaml:1: k: tag '!!str' is not supported"));
  // Quoted and plain values carry no tag.
  YamlMap root = YamlMap::LoadString("name: \"hello\"\nother: 'x'\n", "t.yaml");
  EXPECT_EQ(root.String("name", ""), "hello");
}

TEST(YamlMap, KeysMustBeNames) {
  EXPECT_TRUE(Contains(InputErrorOf([] { YamlMap::LoadString("a: 1\n? [1, 2]\n: x\n", "t.yaml"); }),
                       "t.yaml:2: a key that is not a name"));
}

TEST(YamlMap, ChoiceListsAllowedValues) {
  YamlMap root = YamlMap::LoadString("mode: fast\nside: open\n", "t.yaml");
  EXPECT_EQ(InputErrorOf([&] {
              root.Choice("mode", "slow", {"slow", "medium"});
            }),
            "t.yaml:1: mode: 'fast' is not allowed (allowed: slow, medium)");
  EXPECT_EQ(root.Choice("side", "wall", {"wall", "windows", "open"}), "open");
  EXPECT_EQ(root.Choice("absent", "wall", {"wall", "open"}), "wall");
}

TEST(YamlMap, MalformedYamlGivesFileAndLine) {
  // Line 3 has a second ':' inside a plain scalar value: not valid block YAML.
  const std::string msg =
      InputErrorOf([] { YamlMap::LoadString("a: 1\nb: 2\nc: d: e\n", "broken.yaml"); });
  EXPECT_TRUE(Contains(msg, "broken.yaml:3: malformed YAML"));
  // An unclosed flow sequence.
  EXPECT_TRUE(
      Contains(InputErrorOf([] { YamlMap::LoadString("a: [1, 2\n", "b2.yaml"); }), "b2.yaml:"));
  EXPECT_TRUE(Contains(InputErrorOf([] { YamlMap::LoadString("a: [1, 2\n", "b2.yaml"); }),
                       "malformed YAML"));
}

TEST(YamlMap, TopLevelMustBeAMapping) {
  EXPECT_EQ(InputErrorOf([] { YamlMap::LoadString("", "e.yaml"); }),
            "e.yaml:1: empty document (expected a YAML mapping)");
  EXPECT_TRUE(Contains(InputErrorOf([] { YamlMap::LoadString("- 1\n- 2\n", "l.yaml"); }),
                       "l.yaml:1: top level is not a mapping"));
}

TEST(YamlMap, MissingFileIsAnInputErrorNamingIt) {
  EXPECT_EQ(InputErrorOf([] { YamlMap::LoadFile("/nonexistent/etasim/x.yaml"); }),
            "/nonexistent/etasim/x.yaml: no such file");
}

TEST(YamlMap, IntegerVersusNonInteger) {
  YamlMap root = YamlMap::LoadString("a: 3\nb: 2.5\nc: 100\nd: -4\n", "t.yaml");
  EXPECT_EQ(root.Integer("a", 0, Range::Between(1, 60)), 3);
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.Integer("b", 0); }),
                       "t.yaml:2: b: '2.5' is not an integer"));
  EXPECT_EQ(InputErrorOf([&] { root.Integer("c", 0, Range::Between(1, 60)); }),
            "t.yaml:3: c: '100' is out of range (allowed 1..60)");
  EXPECT_EQ(root.Integer("d", 0), -4);
  EXPECT_EQ(root.Integer("absent", 17), 17);
  // A number reader accepts what an integer reader refuses.
  EXPECT_DOUBLE_EQ(root.Number("b", 0), 2.5);
}

TEST(YamlMap, RequiredValuesReportMissingKeys) {
  YamlMap root = YamlMap::LoadString("a: 1\n", "t.yaml");
  EXPECT_EQ(InputErrorOf([&] { root.RequiredNumber("b", Range::AtLeast(0)); }),
            "t.yaml:1: b: missing (allowed >= 0)");
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.RequiredString("name"); }),
                       "t.yaml:1: name: missing (a string)"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.RequiredVector<2>("at"); }),
                       "t.yaml:1: at: missing (a list of 2 numbers)"));
}

TEST(YamlMap, BoolsStringsAndVectors) {
  YamlMap root = YamlMap::LoadString(
      "on: true\noff: false\nbad: maybe\nname: hello\nlist: [1, 2]\nat: [1.5, -2]\n"
      "three: [1, 2, 3]\n",
      "t.yaml");
  EXPECT_TRUE(root.Bool("on", false));
  EXPECT_FALSE(root.Bool("off", true));
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.Bool("bad", false); }),
                       "t.yaml:3: bad: 'maybe' is not a boolean"));
  EXPECT_EQ(root.String("name", ""), "hello");
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.String("list", ""); }),
                       "t.yaml:5: list: a list of 2 is not a string"));
  const auto at = root.Vector<2>("at", {0, 0});
  EXPECT_EQ(at[0], 1.5);
  EXPECT_EQ(at[1], -2.0);
  EXPECT_EQ(InputErrorOf([&] {
              root.Vector<2>("three", {0, 0});
            }),
            "t.yaml:7: three: a list of 3 is not a list of 2 numbers");
}

TEST(YamlMap, Points2ChecksEveryPoint) {
  YamlMap root =
      YamlMap::LoadString("ok: [[0, 1], [2, 3]]\nshort: [[0, 1]]\nbad: [[0, 1], [2]]\n", "t.yaml");
  const auto ok = root.Points2("ok", 2);
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_EQ(ok[1][0], 2.0);
  EXPECT_EQ(ok[1][1], 3.0);
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.Points2("short", 2); }),
                       "t.yaml:2: short: a list of 1 is not a list of at least 2"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.Points2("bad", 1); }),
                       "t.yaml:3: bad: a list of 1 is not an [x, y] point"));
}

TEST(YamlMap, MapAndMapListCarryTheKeyPath) {
  const std::string text =
      "items:\n"            // 1
      "  - {a: 1}\n"        // 2
      "  - {a: 2, z: 0}\n"  // 3
      "  - 7\n"             // 4
      "section: 5\n";       // 5
  YamlMap root = YamlMap::LoadString(text, "t.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { root.MapList("items"); }),
                       "t.yaml:4: items[2]: '7' is not a mapping of keys"));
  EXPECT_EQ(InputErrorOf([&] { root.Map("section"); }),
            "t.yaml:5: section: '5' is not a mapping of keys");

  YamlMap good = YamlMap::LoadString("items:\n  - {a: 1}\n  - {a: 2, z: 0}\n", "g.yaml");
  auto items = good.MapList("items");
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[1].path(), "items[1]");
  EXPECT_EQ(items[1].Number("a", 0), 2.0);
  EXPECT_EQ(InputErrorOf([&] { items[1].Finish(); }),
            "g.yaml:3: items[1].z: unknown key (allowed: a)");
  // Absent sections read as empty.
  EXPECT_TRUE(good.MapList("nothing").empty());
  EXPECT_FALSE(good.Map("nothing").Has("a"));
}

TEST(YamlMap, FailAtTheMapOrAKey) {
  YamlMap root = YamlMap::LoadString("a: 1\nsub:\n  b: 2\n", "t.yaml");
  YamlMap sub = root.Map("sub");
  EXPECT_EQ(InputErrorOf([&] { sub.Fail("b", "is wrong"); }), "t.yaml:3: sub.b: is wrong");
  EXPECT_EQ(InputErrorOf([&] { sub.Fail("", "is wrong"); }), "t.yaml:3: sub: is wrong");
}

TEST(YamlMap, MessagesAreOneLineEvenWithMultiLineValues) {
  YamlMap root = YamlMap::LoadString("mode: \"fast\\nand\\rloose\"\n", "t.yaml");
  const std::string msg = InputErrorOf([&] { root.Choice("mode", "slow", {"slow", "medium"}); });
  EXPECT_TRUE(Contains(msg, "'fast and loose'"));
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  EXPECT_EQ(msg.find('\r'), std::string::npos);
}

TEST(FormatInputError, OmitsLineAndKeyWhenAbsent) {
  EXPECT_EQ(FormatInputError("f.yaml", 3, "a.b", "bad"), "f.yaml:3: a.b: bad");
  EXPECT_EQ(FormatInputError("f.yaml", 0, "a.b", "bad"), "f.yaml: a.b: bad");
  EXPECT_EQ(FormatInputError("f.yaml", 2, "", "bad"), "f.yaml:2: bad");
  EXPECT_EQ(FormatInputError("", 0, "--out", "bad"), "<input>: --out: bad");
  EXPECT_EQ(FormatInputError("f", 1, "k", "two\nlines"), "f:1: k: two lines");
}

}  // namespace
}  // namespace etasim
