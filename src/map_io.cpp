#include "tracs/map_io.hpp"

#include <fmt/format.h>

#include <ostream>

#include "tracs/input_error.hpp"
#include "tracs/text_lines.hpp"

namespace tracs {

namespace {

bool is_free_char(char c) { return c == '.' || c == 'G' || c == 'S' || c == 'E'; }
bool is_blocked_char(char c) { return c == '@' || c == 'O' || c == 'T' || c == 'W'; }

bool all_blank(const std::vector<TextLine>& lines) {
  for (const auto& l : lines) {
    if (!l.text.empty()) return false;
  }
  return true;
}

// Reads "key value" header lines until the `map` line; returns the index of the first row.
std::size_t parse_header(const std::vector<TextLine>& lines, const std::string& name, long long& height,
                         long long& width) {
  height = width = -1;
  bool type_seen = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& [number, text] = lines[i];
    const auto fields = split_fields(text);
    if (fields.empty()) throw InputError(name, number, "blank line in the header");
    const std::string key(fields[0]);
    if (key == "map") {
      if (fields.size() != 1) throw InputError(name, number, "'map' line has extra text");
      if (!type_seen) throw InputError(name, number, "header has no 'type' line");
      if (height < 0) throw InputError(name, number, "header has no 'height' line");
      if (width < 0) throw InputError(name, number, "header has no 'width' line");
      return i + 1;
    }
    if (key == "type") {
      if (i != 0) throw InputError(name, number, "'type' must be the first line");
      if (fields.size() != 2) throw InputError(name, number, "expected 'type <name>'");
      type_seen = true;
      continue;
    }
    if (i == 0) throw InputError(name, number, fmt::format("expected 'type octile', got '{}'", text));
    if (key != "height" && key != "width") {
      throw InputError(name, number, fmt::format("unknown header line '{}'", text));
    }
    long long v = 0;
    if (fields.size() != 2 || !parse_int(fields[1], 1, kMaxMapSide, v)) {
      throw InputError(name, number, fmt::format("expected '{} N' with 1 <= N <= {}", key, kMaxMapSide));
    }
    long long& slot = key == "height" ? height : width;
    if (slot >= 0) throw InputError(name, number, fmt::format("'{}' given twice", key));
    slot = v;
  }
  if (lines.empty()) throw InputError(name, 0, "empty file");
  throw InputError(name, lines.back().number, "header ends without a 'map' line");
}

Grid parse_map_lines(const std::vector<TextLine>& lines, const std::string& name) {
  if (all_blank(lines)) throw InputError(name, 0, "empty file");
  long long height = 0;
  long long width = 0;
  const std::size_t first = parse_header(lines, name, height, width);
  if (height * width > kMaxMapCells) {
    throw InputError(
        name, lines[first - 1].number,
        fmt::format("map of {}x{} cells is larger than the limit of {} cells", width, height, kMaxMapCells));
  }
  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(height);
  if (lines.size() - first < h) {  // before allocating: a short file cannot claim a huge map
    throw InputError(name, lines.back().number,
                     fmt::format("map has {} rows, header says height {}", lines.size() - first, height));
  }
  std::vector<std::uint8_t> mask(w * h, 0);
  for (std::size_t y = 0; y < h; ++y) {
    if (first + y >= lines.size()) {
      const int at = lines.back().number;
      throw InputError(name, at, fmt::format("map has {} rows, header says height {}", y, height));
    }
    const auto& [number, row] = lines[first + y];
    if (row.size() != w) {
      throw InputError(name, number,
                       fmt::format("row {} has {} cells, header says width {}", y, row.size(), width));
    }
    for (std::size_t x = 0; x < w; ++x) {
      const char c = row[x];
      if (is_free_char(c)) {
        mask[y * w + x] = 1;
      } else if (!is_blocked_char(c)) {
        throw InputError(
            name, number,
            fmt::format("unknown map character '{}' at column {}",
                        (c >= 32 && c < 127) ? std::string(1, c)
                                             : fmt::format("\\x{:02x}", static_cast<unsigned char>(c)),
                        x + 1));
      }
    }
  }
  for (std::size_t i = first + h; i < lines.size(); ++i) {
    if (!lines[i].text.empty()) {
      throw InputError(name, lines[i].number, fmt::format("more rows than the header's height {}", height));
    }
  }
  return Grid(static_cast<int>(width), static_cast<int>(height), std::move(mask));
}

}  // namespace

Grid parse_map(std::istream& in, const std::string& name) { return parse_map_lines(read_lines(in), name); }

Grid read_map(const std::filesystem::path& file) {
  return parse_map_lines(read_file_lines(file), file.string());
}

void write_map(std::ostream& out, const Grid& grid) {
  out << "type octile\nheight " << grid.height() << "\nwidth " << grid.width() << "\nmap\n";
  std::string row(static_cast<std::size_t>(grid.width()), '.');
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) row[x] = grid.is_free(Point{x, y}) ? '.' : '@';
    out << row << '\n';
  }
}

}  // namespace tracs
