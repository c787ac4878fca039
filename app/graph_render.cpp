#include "graph_render.hpp"

#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

#include "tracs/atomic_file.hpp"

namespace tracs::cli {

namespace {

struct Rgb {
  double r, g, b;
};
constexpr Rgb kEastColor{0.84, 0.15, 0.16};
constexpr Rgb kWestColor{0.12, 0.47, 0.71};
constexpr Rgb kSouthColor{1.00, 0.60, 0.10};
constexpr Rgb kNorthColor{0.17, 0.63, 0.17};
constexpr Rgb kTwoWayColor{1.00, 0.90, 0.25};
constexpr Rgb kNoMoveColor{0.92, 0.92, 0.92};
constexpr Rgb kBlockedColor{0.25, 0.25, 0.28};

void set(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

Rgb axis_color(std::uint8_t moves, bool horizontal) {
  const std::uint8_t plus = horizontal ? kEast : kSouth;
  const std::uint8_t minus = horizontal ? kWest : kNorth;
  const bool p = moves & plus;
  const bool m = moves & minus;
  if (p && m) return kTwoWayColor;
  if (p) return horizontal ? kEastColor : kSouthColor;
  if (m) return horizontal ? kWestColor : kNorthColor;
  return kNoMoveColor;
}

// Fills cell (x, y): one colour, or split along the diagonal when both axes carry moves.
void fill_cell(cairo_t* cr, const RoutingGraph& g, Cell c, double s, double x, double y) {
  const std::uint8_t m = g.moves(c);
  const bool horizontal = m & (kEast | kWest);
  const bool vertical = m & (kSouth | kNorth);
  if (g.is_two_way(c)) {
    set(cr, kTwoWayColor);
    cairo_rectangle(cr, x, y, s, s);
    cairo_fill(cr);
    return;
  }
  if (horizontal != vertical) {
    set(cr, axis_color(m, horizontal));
    cairo_rectangle(cr, x, y, s, s);
    cairo_fill(cr);
    return;
  }
  set(cr, axis_color(m, true));
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + s, y);
  cairo_line_to(cr, x, y + s);
  cairo_close_path(cr);
  cairo_fill(cr);
  set(cr, axis_color(m, false));
  cairo_move_to(cr, x + s, y);
  cairo_line_to(cr, x + s, y + s);
  cairo_line_to(cr, x, y + s);
  cairo_close_path(cr);
  cairo_fill(cr);
}

// A small arrow head from the cell centre towards each allowed neighbour.
void draw_arrows(cairo_t* cr, std::uint8_t moves, double s, double x, double y) {
  const double cx = x + s / 2;
  const double cy = y + s / 2;
  const double r = s * 0.42;
  const double w = s * 0.16;
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  for (Move mv : kMoves) {
    if (!(moves & mv)) continue;
    const double dx = mv == kEast ? 1 : mv == kWest ? -1 : 0;
    const double dy = mv == kSouth ? 1 : mv == kNorth ? -1 : 0;
    const double tipx = cx + dx * r;
    const double tipy = cy + dy * r;
    const double bx = cx + dx * r * 0.45;
    const double by = cy + dy * r * 0.45;
    cairo_move_to(cr, tipx, tipy);
    cairo_line_to(cr, bx - dy * w, by + dx * w);
    cairo_line_to(cr, bx + dy * w, by - dx * w);
    cairo_close_path(cr);
    cairo_fill(cr);
  }
}

void draw_legend(cairo_t* cr, double top, double width) {
  const struct {
    Rgb color;
    const char* text;
  } items[] = {{kEastColor, "east"},   {kWestColor, "west"},      {kSouthColor, "south"},
               {kNorthColor, "north"}, {kTwoWayColor, "two-way"}, {kBlockedColor, "blocked"}};
  const double box = 14;
  double x = 8;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  for (const auto& item : items) {
    set(cr, item.color);
    cairo_rectangle(cr, x, top + 6, box, box);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + box + 4, top + 6 + box - 2);
    cairo_show_text(cr, item.text);
    x += box + 14 + 8.0 * static_cast<double>(std::string(item.text).size());
    if (x > width - 60) break;
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, x, top + 6 + box - 2);
  cairo_show_text(cr, "split cell: horizontal / vertical direction;  dot: junction");
}

cairo_status_t write_chunk(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return out->good() ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

void render_graph_png(const BuiltGraph& built, const std::filesystem::path& file,
                      const RenderOptions& options) {
  const RoutingGraph& g = built.graph;
  const Grid& grid = g.grid();
  const int s =
      options.cell_px > 0 ? options.cell_px : std::clamp(2400 / std::max(grid.width(), grid.height()), 1, 24);
  const int legend = 32;
  const int width = std::max(grid.width() * s, 900);
  const int height = grid.height() * s + legend;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                             " image for " + file.string());
  }
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> ctx(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_antialias(cr, s >= 8 ? CAIRO_ANTIALIAS_DEFAULT : CAIRO_ANTIALIAS_NONE);
  for (Cell c = 0; c < static_cast<Cell>(grid.size()); ++c) {
    const Point p = grid.point(c);
    const double x = p.x * s;
    const double y = p.y * s;
    if (!grid.is_free(c)) {
      set(cr, kBlockedColor);
      cairo_rectangle(cr, x, y, s, s);
      cairo_fill(cr);
      continue;
    }
    fill_cell(cr, g, c, s, x, y);
    if (s >= 8) {
      draw_arrows(cr, g.moves(c), s, x, y);
      if (g.is_junction(c)) {
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_arc(cr, x + s / 2.0, y + s / 2.0, s * 0.12, 0, 6.2832);
        cairo_fill(cr);
      }
    }
  }
  draw_legend(cr, grid.height() * s, width);
  ctx.reset();
  cairo_surface_flush(surface.get());
  write_file_atomic(file, [&](std::ostream& out) {
    if (cairo_surface_write_to_png_stream(surface.get(), write_chunk, &out) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("cannot encode PNG for " + file.string());
    }
  });
  surface.reset();
  // Drops cairo's font caches and fontconfig's, which otherwise live until exit (reported as
  // leaks by LeakSanitizer). Nothing draws text after this in one CLI run.
  cairo_debug_reset_static_data();
  FcFini();
}

}  // namespace tracs::cli
