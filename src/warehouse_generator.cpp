#include "tracs/warehouse_generator.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "tracs/map_io.hpp"

namespace tracs {

namespace {

struct Preset {
  const char* name;
  WarehouseLayout layout;
};

// See the table in warehouse_generator.hpp; the tests check each size.
const Preset kPresets[] = {
    {"81x125", {10, 2, 1, 1, 26, 8, 1, 17, 17, true}},
    {"207x457", {10, 2, 1, 3, 68, 32, 1, 20, 20, true}},
    {"307x927", {12, 2, 1, 3, 100, 58, 3, 26, 26, true}},
};

void check_layout(const WarehouseLayout& l) {
  auto at_least = [](int v, int lo, const char* what) {
    if (v < lo)
      throw std::invalid_argument(fmt::format("warehouse layout: {} must be >= {}, got {}", what, lo, v));
  };
  at_least(l.shelf_length, 1, "shelf_length");
  at_least(l.shelf_depth, 1, "shelf_depth");
  at_least(l.aisle_width, 1, "aisle_width");
  at_least(l.cross_aisle_width, 1, "cross_aisle_width");
  at_least(l.block_rows, 1, "block_rows");
  at_least(l.block_cols, 1, "block_cols");
  at_least(l.border, 0, "border");
  at_least(l.workstation_left, 0, "workstation_left");
  at_least(l.workstation_right, 0, "workstation_right");
  // Sizes in 64 bits so that absurd inputs are reported, not overflowed.
  const long long w = 2LL * l.wall + l.workstation_left + l.workstation_right + 2LL * l.border +
                      1LL * l.block_cols * l.shelf_length + (l.block_cols - 1LL) * l.cross_aisle_width;
  const long long h = 2LL * l.wall + 2LL * l.border + 1LL * l.block_rows * l.shelf_depth +
                      (l.block_rows - 1LL) * l.aisle_width;
  if (w > kMaxMapSide || h > kMaxMapSide || w * h > kMaxMapCells) {
    throw std::invalid_argument(
        fmt::format("warehouse layout: {}x{} (height x width) exceeds the map size limit", h, w));
  }
}

}  // namespace

int WarehouseLayout::width() const {
  return 2 * wall + workstation_left + workstation_right + 2 * border + block_cols * shelf_length +
         (block_cols - 1) * cross_aisle_width;
}

int WarehouseLayout::height() const {
  return 2 * wall + 2 * border + block_rows * shelf_depth + (block_rows - 1) * aisle_width;
}

Grid generate_warehouse(const WarehouseLayout& l) {
  check_layout(l);
  const int w = l.width();
  const int h = l.height();
  std::vector<std::uint8_t> free(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 1);
  auto block = [&](int x, int y) { free[static_cast<std::size_t>(y) * w + x] = 0; };
  if (l.wall) {
    for (int x = 0; x < w; ++x) {
      block(x, 0);
      block(x, h - 1);
    }
    for (int y = 0; y < h; ++y) {
      block(0, y);
      block(w - 1, y);
    }
  }
  const int x0 = (l.wall ? 1 : 0) + l.workstation_left + l.border;
  const int y0 = (l.wall ? 1 : 0) + l.border;
  for (int r = 0; r < l.block_rows; ++r) {
    const int top = y0 + r * (l.shelf_depth + l.aisle_width);
    for (int c = 0; c < l.block_cols; ++c) {
      const int left = x0 + c * (l.shelf_length + l.cross_aisle_width);
      for (int y = top; y < top + l.shelf_depth; ++y) {
        for (int x = left; x < left + l.shelf_length; ++x) block(x, y);
      }
    }
  }
  return Grid(w, h, std::move(free));
}

WarehouseLayout warehouse_preset(std::string_view name) {
  for (const Preset& p : kPresets) {
    if (name == p.name) return p.layout;
  }
  std::string names;
  for (const auto& n : warehouse_preset_names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument(fmt::format("unknown warehouse preset '{}' (valid: {})", name, names));
}

std::vector<std::string> warehouse_preset_names() {
  std::vector<std::string> out;
  for (const Preset& p : kPresets) out.emplace_back(p.name);
  return out;
}

}  // namespace tracs
