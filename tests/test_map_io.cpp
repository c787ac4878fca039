#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "tracs/input_error.hpp"
#include "tracs/map_io.hpp"

namespace tracs {
namespace {

// The message parse_map throws for `text`, or "" when it parses.
std::string map_error(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_map(in, "m.map");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kHeader = "type octile\nheight 2\nwidth 3\nmap\n";

TEST(MapIo, ParsesFreeAndBlockedCharacters) {
  std::istringstream in("type octile\nheight 2\nwidth 4\nmap\n.GSE\n@OTW\n");
  const Grid g = parse_map(in, "m.map");
  ASSERT_EQ(g.width(), 4);
  ASSERT_EQ(g.height(), 2);
  for (int x = 0; x < 4; ++x) {
    EXPECT_TRUE(g.is_free(Point{x, 0})) << x;
    EXPECT_FALSE(g.is_free(Point{x, 1})) << x;
  }
}

TEST(MapIo, EmptyFile) {
  EXPECT_EQ(map_error(""), "m.map: empty file");
  EXPECT_EQ(map_error("\n \n"), "m.map: empty file");
}

TEST(MapIo, MissingHeader) {
  EXPECT_EQ(map_error("...\n...\n"), "m.map:1: expected 'type octile', got '...'");
  EXPECT_EQ(map_error("type octile\nwidth 3\nmap\n...\n"), "m.map:3: header has no 'height' line");
  EXPECT_EQ(map_error("type octile\nheight 1\nmap\n...\n"), "m.map:3: header has no 'width' line");
  EXPECT_EQ(map_error("type octile\nheight 1\nwidth 3\n"), "m.map:3: header ends without a 'map' line");
}

TEST(MapIo, GarbledHeader) {
  EXPECT_EQ(map_error("type octile\nheight two\nwidth 3\nmap\n...\n"),
            "m.map:2: expected 'height N' with 1 <= N <= 1000000");
  EXPECT_EQ(map_error("type octile\nheight 1\nwidth -3\nmap\n...\n"),
            "m.map:3: expected 'width N' with 1 <= N <= 1000000");
  EXPECT_EQ(map_error("type octile\nheight 1\nwidth 3 4\nmap\n...\n"),
            "m.map:3: expected 'width N' with 1 <= N <= 1000000");
  EXPECT_EQ(map_error("type octile\nheigth 1\nwidth 3\nmap\n...\n"),
            "m.map:2: unknown header line 'heigth 1'");
  EXPECT_EQ(map_error("type octile\nheight 1\nheight 1\nwidth 3\nmap\n...\n"),
            "m.map:3: 'height' given twice");
  EXPECT_EQ(map_error("type octile\nheight 1\nwidth 3\nmap extra\n...\n"),
            "m.map:4: 'map' line has extra text");
}

TEST(MapIo, TooFewRows) {
  EXPECT_EQ(map_error(kHeader + "...\n"), "m.map:5: map has 1 rows, header says height 2");
  EXPECT_EQ(map_error(kHeader), "m.map:4: map has 0 rows, header says height 2");
}

TEST(MapIo, RowTooLongOrShort) {
  EXPECT_EQ(map_error(kHeader + "...\n....\n"), "m.map:6: row 1 has 4 cells, header says width 3");
  EXPECT_EQ(map_error(kHeader + "..\n...\n"), "m.map:5: row 0 has 2 cells, header says width 3");
}

TEST(MapIo, ExtraRows) {
  EXPECT_EQ(map_error(kHeader + "...\n...\n...\n"), "m.map:7: more rows than the header's height 2");
  // Blank lines after the last row are tolerated.
  EXPECT_EQ(map_error(kHeader + "...\n...\n\n\n"), "");
}

TEST(MapIo, UnknownCharacter) {
  EXPECT_EQ(map_error(kHeader + "...\n.x.\n"), "m.map:6: unknown map character 'x' at column 2");
  EXPECT_EQ(map_error(kHeader + ". .\n...\n"), "m.map:5: unknown map character ' ' at column 2");
  EXPECT_EQ(map_error(kHeader + "..\x01\n...\n"), "m.map:5: unknown map character '\\x01' at column 3");
}

TEST(MapIo, CrlfAndTrailingBlanksAccepted) {
  std::istringstream in("type octile\r\nheight 2 \r\nwidth 3\r\nmap\r\n.@.\r\n...  \r\n");
  const Grid g = parse_map(in, "m.map");
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.free_count(), 5u);
}

TEST(MapIo, MissingFile) {
  const std::string path = std::string(TRACS_TEST_DATA) + "/does-not-exist.map";
  try {
    read_map(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no such file");
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(MapIo, ReadsMovingAiWarehouse) {
  const Grid g = read_map(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1.map");
  EXPECT_EQ(g.width(), 161);
  EXPECT_EQ(g.height(), 63);
  EXPECT_FALSE(g.is_free(Point{0, 0}));
  EXPECT_TRUE(g.is_free(Point{1, 1}));
  EXPECT_FALSE(g.is_free(Point{26, 2}));  // first shelf cell
  EXPECT_TRUE(g.is_free(Point{36, 2}));   // gap between shelves
}

TEST(MapIo, WriteReadRoundTrip) {
  const Grid g = read_map(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1.map");
  std::stringstream s;
  write_map(s, g);
  const Grid back = parse_map(s, "round.map");
  ASSERT_EQ(back.width(), g.width());
  ASSERT_EQ(back.height(), g.height());
  for (Cell c = 0; c < static_cast<Cell>(g.size()); ++c) ASSERT_EQ(back.is_free(c), g.is_free(c)) << c;
}

}  // namespace
}  // namespace tracs
