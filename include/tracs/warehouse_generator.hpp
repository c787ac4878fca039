// Generated warehouse maps (SPEC §6) in the style of the MovingAI warehouse maps: a wall,
// a border corridor, open workstation areas at the left and right, and between them a grid
// of shelf blocks (shelf_length cells along the aisle x shelf_depth rows) separated by
// horizontal aisles and vertical cross aisles. Every free cell is in one connected region.
//
//   width  = 2*wall + workstation_left + workstation_right + 2*border
//            + block_cols*shelf_length + (block_cols-1)*cross_aisle_width
//   height = 2*wall + 2*border + block_rows*shelf_depth + (block_rows-1)*aisle_width
//
// Presets are named height x width after the grids of the TRACS paper (Erande & Tiwari, "TRACS:
// A Geometry-Aware Framework for Scalable Multi-Agent Path Finding in Warehouses", sec. III:
// the 81x125 fixed-scene warehouse, the 207x457 and 307x927 budget warehouses). The paper
// gives only their sizes and "different aisle spacings"; the layouts below are ours:
//   name     shelf L x D  aisle  cross  blocks R x C  border  workst. L/R  wall  free cells
//   81x125   10 x 2       1      1      26 x 8        1       17 / 17      1     5,557
//   207x457  10 x 2       1      3      68 x 32       1       20 / 20      1     49,755
//   307x927  12 x 2       1      3      100 x 58      3       26 / 26      1     142,925
// (MovingAI's warehouse-10-20-10-2-1, 63x161, is shelf 10x2, aisle 1, cross 1, blocks 20x10,
// border 1, workstations 24/24.)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tracs/grid.hpp"

namespace tracs {

struct WarehouseLayout {
  int shelf_length = 10;       // cells of one shelf block along its aisle (x)
  int shelf_depth = 2;         // rows of one shelf block (y)
  int aisle_width = 1;         // free rows between vertically adjacent blocks
  int cross_aisle_width = 1;   // free columns between horizontally adjacent blocks
  int block_rows = 10;         // shelf blocks stacked top to bottom
  int block_cols = 10;         // shelf blocks side by side
  int border = 1;              // free corridor between the shelf area and the wall/workstations
  int workstation_left = 10;   // open area width left of the shelf area
  int workstation_right = 10;  // open area width right of the shelf area
  bool wall = true;            // a ring of blocked cells around everything

  int width() const;
  int height() const;
};

// Throws std::invalid_argument naming the bad field (sizes < 1, negative border or
// workstation width, or a map larger than kMaxMapSide / kMaxMapCells of map_io.hpp).
Grid generate_warehouse(const WarehouseLayout& layout);

// Throws std::invalid_argument listing the valid names for an unknown one.
WarehouseLayout warehouse_preset(std::string_view name);
std::vector<std::string> warehouse_preset_names();

}  // namespace tracs
