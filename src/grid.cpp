#include "tracs/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace tracs {

Grid::Grid(int width, int height, std::vector<std::uint8_t> free_mask)
    : width_(width), height_(height), free_(std::move(free_mask)) {
  if (width <= 0 || height <= 0 ||
      free_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("Grid: mask size does not match width x height");
  }
  free_count_ = static_cast<std::size_t>(
      std::count_if(free_.begin(), free_.end(), [](std::uint8_t v) { return v != 0; }));
}

Cell Grid::step(Cell c, Move m) const {
  const int x = c % width_;
  const int y = c / width_;
  Cell n = kNoCell;
  switch (m) {
    case kEast:
      n = x + 1 < width_ ? c + 1 : kNoCell;
      break;
    case kWest:
      n = x > 0 ? c - 1 : kNoCell;
      break;
    case kSouth:
      n = y + 1 < height_ ? c + width_ : kNoCell;
      break;
    case kNorth:
      n = y > 0 ? c - width_ : kNoCell;
      break;
  }
  return (n != kNoCell && free_[n]) ? n : kNoCell;
}

std::uint8_t Grid::move_between(Cell a, Cell b) const {
  const Point pa = point(a);
  const Point pb = point(b);
  if (pa.y == pb.y && pb.x == pa.x + 1) return kEast;
  if (pa.y == pb.y && pb.x == pa.x - 1) return kWest;
  if (pa.x == pb.x && pb.y == pa.y + 1) return kSouth;
  if (pa.x == pb.x && pb.y == pa.y - 1) return kNorth;
  return 0;
}

std::string cell_text(const Grid& grid, Cell c) {
  const Point p = grid.point(c);
  return fmt::format("({},{})", p.x, p.y);
}

}  // namespace tracs
