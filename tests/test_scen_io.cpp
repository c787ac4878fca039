#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tracs/input_error.hpp"
#include "tracs/scen_io.hpp"

namespace tracs {
namespace {

std::string scen_error(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_scen(in, "s.scen");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenIo, ParsesRows) {
  std::istringstream in("version 1\n3\tm.map\t4\t2\t0\t1\t3\t0\t4.5\n0\tm.map\t4\t2\t1\t1\t1\t1\t0\n");
  const Scenario s = parse_scen(in, "s.scen");
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.file, "s.scen");
  EXPECT_EQ(s.rows[0].bucket, 3);
  EXPECT_EQ(s.rows[0].map, "m.map");
  EXPECT_EQ(s.rows[0].map_width, 4);
  EXPECT_EQ(s.rows[0].map_height, 2);
  EXPECT_EQ(s.rows[0].start, (Point{0, 1}));
  EXPECT_EQ(s.rows[0].goal, (Point{3, 0}));
  EXPECT_DOUBLE_EQ(s.rows[0].optimal, 4.5);
  EXPECT_EQ(s.rows[0].line, 2);
  EXPECT_EQ(s.rows[1].line, 3);
}

TEST(ScenIo, EmptyFile) {
  EXPECT_EQ(scen_error(""), "s.scen: empty file");
  EXPECT_EQ(scen_error("\n\n"), "s.scen: empty file");
}

TEST(ScenIo, MissingOrGarbledHeader) {
  EXPECT_EQ(scen_error("0\tm.map\t4\t2\t0\t1\t3\t0\t4\n"),
            "s.scen:1: expected 'version 1', got '0\tm.map\t4\t2\t0\t1\t3\t0\t4'");
  EXPECT_EQ(scen_error("version\n"), "s.scen:1: expected 'version 1', got 'version'");
  EXPECT_EQ(scen_error("version one\n"), "s.scen:1: expected 'version 1', got 'version one'");
}

TEST(ScenIo, WrongFieldCount) {
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t4\t2\t0\t1\t3\t0\n"),
            "s.scen:2: expected 9 fields (bucket map width height sx sy gx gy optimal), got 8");
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t4\t2\t0\t1\t3\t0\t4\t9\n"),
            "s.scen:2: expected 9 fields (bucket map width height sx sy gx gy optimal), got 10");
}

TEST(ScenIo, NonNumber) {
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t4\t2\t0\t1\t3\t0\t4\n0\tm.map\t4\t2\tx\t1\t3\t0\t4\n"),
            "s.scen:3: field 'sx' is not a valid integer: 'x'");
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t4\t2\t0\t1\t3\t0.5\t4\n"),
            "s.scen:2: field 'gy' is not a valid integer: '0.5'");
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t4\t2\t0\t1\t3\t0\tfour\n"),
            "s.scen:2: field 'optimal' is not a number: 'four'");
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t0\t2\t0\t1\t3\t0\t4\n"),
            "s.scen:2: field 'width' is not a valid integer: '0'");
}

TEST(ScenIo, CrlfAndSpaceSeparatedAccepted) {
  std::istringstream in("version 1\r\n0\tm.map\t4\t2\t0\t1\t3\t0\t4\r\n1 m.map 4 2 1 1 2 0 2 \r\n");
  const Scenario s = parse_scen(in, "s.scen");
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(s.rows[0].optimal, 4.0);
  EXPECT_EQ(s.rows[1].goal, (Point{2, 0}));
}

TEST(ScenIo, MissingFile) {
  const std::string path = std::string(TRACS_TEST_DATA) + "/does-not-exist.scen";
  try {
    read_scen(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no such file");
  }
}

TEST(ScenIo, ReadsMovingAiScen) {
  const Scenario s = read_scen(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1-random-1.scen");
  ASSERT_GE(s.rows.size(), 1000u);
  EXPECT_EQ(s.rows[0].map, "warehouse-10-20-10-2-1.map");
  EXPECT_EQ(s.rows[0].start, (Point{143, 57}));
  EXPECT_EQ(s.rows[0].goal, (Point{10, 16}));
  EXPECT_EQ(s.rows[0].bucket, 40);
}

TEST(ScenIo, WriteReadRoundTrip) {
  const Scenario s = read_scen(std::string(TRACS_TEST_DATA) + "/warehouse-10-20-10-2-1-random-2.scen");
  std::stringstream out;
  write_scen(out, s.rows);
  const Scenario back = parse_scen(out, "round.scen");
  ASSERT_EQ(back.rows.size(), s.rows.size());
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const ScenRow& a = s.rows[i];
    const ScenRow& b = back.rows[i];
    ASSERT_EQ(a.bucket, b.bucket) << i;
    ASSERT_EQ(a.map, b.map) << i;
    ASSERT_EQ(a.map_width, b.map_width) << i;
    ASSERT_EQ(a.map_height, b.map_height) << i;
    ASSERT_EQ(a.start, b.start) << i;
    ASSERT_EQ(a.goal, b.goal) << i;
    ASSERT_NEAR(a.optimal, b.optimal, 1e-8) << i;
  }
}

}  // namespace
}  // namespace tracs
