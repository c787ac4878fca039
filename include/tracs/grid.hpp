// Occupancy grid W = (C, O) of the paper: free cells and static obstacles.
// Coordinates follow MovingAI: x = column, y = row, origin top-left.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace tracs {

using Cell = std::int32_t;  // y * width + x
inline constexpr Cell kNoCell = -1;

struct Point {
  int x = 0;
  int y = 0;
  friend constexpr bool operator==(Point, Point) = default;
};

// Moves between two points on the 4-connected grid with no walls: a lower bound on any path.
inline int manhattan(Point a, Point b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }

// Move bits as used in every allowed-moves mask (SPEC, `tracs graph --json`).
enum Move : std::uint8_t { kEast = 1, kWest = 2, kSouth = 4, kNorth = 8 };
inline constexpr std::array<Move, 4> kMoves = {kEast, kWest, kSouth, kNorth};
inline constexpr std::uint8_t kAllMoves = 15;

constexpr Move opposite(Move m) {
  switch (m) {
    case kEast:
      return kWest;
    case kWest:
      return kEast;
    case kSouth:
      return kNorth;
    default:
      return kSouth;
  }
}

class Grid {
 public:
  Grid() = default;
  // free_mask[y * width + x] != 0 marks a traversable cell.
  Grid(int width, int height, std::vector<std::uint8_t> free_mask);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return free_.size(); }
  std::size_t free_count() const { return free_count_; }

  bool contains(Point p) const { return p.x >= 0 && p.y >= 0 && p.x < width_ && p.y < height_; }
  bool is_free(Cell c) const { return c >= 0 && static_cast<std::size_t>(c) < free_.size() && free_[c]; }
  bool is_free(Point p) const { return contains(p) && free_[cell(p)]; }
  // The mask the grid was made from: nonzero at each free cell.
  const std::vector<std::uint8_t>& free_mask() const { return free_; }
  Cell cell(Point p) const { return p.y * width_ + p.x; }
  Point point(Cell c) const { return {c % width_, c / width_}; }
  int manhattan(Cell a, Cell b) const { return tracs::manhattan(point(a), point(b)); }

  // The free neighbour of cell c (of this grid) in direction m, or kNoCell. Inline and
  // division-free: every search calls it in its inner loop.
  Cell step(Cell c, Move m) const { return (open_[c] & m) ? c + delta_[m] : kNoCell; }
  // The move that takes a to its 4-neighbour b; 0 when they are not adjacent.
  std::uint8_t move_between(Cell a, Cell b) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::size_t free_count_ = 0;
  std::vector<std::uint8_t> free_;
  std::vector<std::uint8_t> open_;  // per cell: the Move bits whose neighbour is in the grid and free
  std::array<Cell, 9> delta_{};     // cell offset of each Move, indexed by its bit
};

// "(x,y)" of a cell, as failure messages name cells.
std::string cell_text(const Grid& grid, Cell c);

}  // namespace tracs
