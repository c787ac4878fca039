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
  delta_[kEast] = 1;
  delta_[kWest] = -1;
  delta_[kSouth] = width_;
  delta_[kNorth] = -width_;
  open_.assign(free_.size(), 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const Cell c = cell({x, y});
      std::uint8_t bits = 0;
      if (x + 1 < width_ && free_[c + 1]) bits |= kEast;
      if (x > 0 && free_[c - 1]) bits |= kWest;
      if (y + 1 < height_ && free_[c + width_]) bits |= kSouth;
      if (y > 0 && free_[c - width_]) bits |= kNorth;
      open_[c] = bits;
    }
  }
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
