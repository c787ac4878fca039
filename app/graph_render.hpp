// PNG picture of a routing graph's traffic policy (`tracs graph --png`), drawn with cairo.
#pragma once

#include <filesystem>

#include "tracs/graph_builder.hpp"

namespace tracs::cli {

struct RenderOptions {
  int cell_px = 0;  // pixels per cell; 0 picks one that keeps the image near 2400 px wide
};

// Colours: east red, west blue, south orange, north green; a cell with a horizontal and a
// vertical direction is split along its diagonal; two-way links yellow; blocked cells dark.
// With >= 8 px per cell, arrows show each allowed move and junctions get a dot.
// Throws std::runtime_error when the file cannot be written.
void render_graph_png(const BuiltGraph& built, const std::filesystem::path& file,
                      const RenderOptions& options = {});

}  // namespace tracs::cli
