// The occupancy table of plan improvement (src/occupancy_table.hpp): who stands on a cell at a
// step, and the branch-free lookup of a cell's stays that the safe-interval search runs on,
// checked against a plain scan over random tables, and the table built at once.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "occupancy_table.hpp"

namespace tracs::improve_detail {
namespace {

// The index of the first stay on v beginning after step t, by a scan.
std::size_t scan_first_after(const OccupancyTable& occ, std::int32_t v, std::int32_t t) {
  const auto& s = occ.stays(v);
  std::size_t k = 0;
  while (k < s.size() && s[k].first <= t) ++k;
  return k;
}

TEST(OccupancyTable, StaysAndOccupantsOfAPath) {
  OccupancyTable occ(4);
  occ.add(7, {0, 1, 1, 2});  // cell 1 at steps 1-2, then parked on 2 from step 3
  EXPECT_EQ(occ.occupant(0, 0), 7);
  EXPECT_EQ(occ.occupant(0, 1), -1);
  EXPECT_EQ(occ.occupant(1, 2), 7);
  EXPECT_EQ(occ.occupant(2, 2), -1);
  EXPECT_EQ(occ.occupant(2, 1'000'000), 7);
  EXPECT_EQ(occ.free_from(1), 3);
  EXPECT_EQ(occ.free_from(2), kForever);
  EXPECT_EQ(occ.free_from(3), 0);
  EXPECT_EQ(occ.first_after(1, 0), 0u);
  EXPECT_EQ(occ.first_after(1, 1), 1u);
  EXPECT_FALSE(occ.fits({3, 1}));  // step 1 on cell 1 is taken
  EXPECT_TRUE(occ.fits({3, 3, 3, 1}));
  occ.remove(7, {0, 1, 1, 2});
  EXPECT_EQ(occ.occupant(2, 5), -1);
  EXPECT_TRUE(occ.stays(1).empty());
}

TEST(OccupancyTable, UnderVanishTheLastCellIsFreeAfterTheLastStep) {
  OccupancyTable occ(4, /*vanish=*/true);
  occ.add(7, {0, 1, 1, 2});  // on cell 2 at step 3, then gone
  EXPECT_EQ(occ.occupant(2, 3), 7);
  EXPECT_EQ(occ.occupant(2, 4), -1);
  EXPECT_EQ(occ.free_from(2), 4);
  EXPECT_TRUE(occ.fits({3, 3, 3, 3, 2}));  // onto 2 the step after it left
  EXPECT_FALSE(occ.fits({3, 3, 3, 2}));
  EXPECT_TRUE(occ.fits({3}));  // a robot leaving at once parks nowhere
  OccupancyTable stay(4);
  stay.add(7, {0, 1, 1, 2});
  EXPECT_FALSE(stay.fits({3, 3, 3, 3, 2}));
}

TEST(OccupancyTable, LookupsMatchAScanOnRandomTables) {
  std::mt19937 rng(12345);
  constexpr std::int32_t kCells = 6;
  for (int round = 0; round < 40; ++round) {
    OccupancyTable occ(kCells);
    const int robots = static_cast<int>(rng() % 30);
    for (int r = 0; r < robots; ++r) {
      // Paths that wait and revisit cells; the table takes them as they are.
      DensePath p(1 + rng() % 40);
      for (auto& v : p) v = static_cast<std::int32_t>(rng() % kCells);
      occ.add(r, p);
    }
    std::vector<std::uint32_t> hint(kCells, 0);
    for (int q = 0; q < 400; ++q) {
      const auto v = static_cast<std::int32_t>(rng() % kCells);
      const auto t = static_cast<std::int32_t>(rng() % 50) - 2;
      const std::size_t want = scan_first_after(occ, v, t);
      ASSERT_EQ(occ.first_after(v, t), want) << "round " << round << " cell " << v << " step " << t;
      ASSERT_EQ(occ.first_after(v, t, hint[static_cast<std::size_t>(v)]), want);
      if (q % 7 == 0) hint[static_cast<std::size_t>(v)] = static_cast<std::uint32_t>(rng() % 100);  // stale
    }
  }
}

TEST(OccupancyTable, AssignBuildsTheTableThatAddsDo) {
  std::mt19937 rng(777);
  constexpr std::int32_t kCells = 5;
  for (int round = 0; round < 30; ++round) {
    std::vector<DensePath> paths(rng() % 20);
    for (auto& p : paths) {
      p.resize(1 + rng() % 30);
      for (auto& v : p) v = static_cast<std::int32_t>(rng() % kCells);
    }
    OccupancyTable one_by_one(kCells), at_once(kCells);
    for (std::size_t i = 0; i < paths.size(); ++i) one_by_one.add(static_cast<std::int32_t>(i), paths[i]);
    at_once.add(99, {0, 1, 2});  // replaced by assign()
    at_once.assign(paths);
    for (std::int32_t v = 0; v < kCells; ++v) {
      const auto& a = one_by_one.stays(v);
      const auto& b = at_once.stays(v);
      ASSERT_EQ(a.size(), b.size()) << "round " << round << " cell " << v;
      for (std::size_t k = 0; k < a.size(); ++k) {  // the same stays in the same order
        EXPECT_EQ(a[k].first, b[k].first);
        EXPECT_EQ(a[k].last, b[k].last);
        EXPECT_EQ(a[k].robot, b[k].robot);
      }
    }
  }
}

}  // namespace
}  // namespace tracs::improve_detail
