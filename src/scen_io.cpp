#include "tracs/scen_io.hpp"

#include <fmt/format.h>

#include <ostream>

#include "tracs/input_error.hpp"
#include "tracs/text_lines.hpp"

namespace tracs {

namespace {

ScenRow parse_row(const TextLine& line, const std::string& name) {
  const auto f = split_fields(line.text);
  if (f.size() != 9) {
    throw InputError(name, line.number,
                     fmt::format("expected 9 fields (bucket map width height sx sy gx gy "
                                 "optimal), got {}",
                                 f.size()));
  }
  static constexpr const char* kNames[] = {"bucket", "map", "width", "height", "sx",
                                           "sy",     "gx",  "gy",    "optimal"};
  long long v[8] = {};
  for (int i : {0, 2, 3, 4, 5, 6, 7}) {
    const long long lo = (i == 2 || i == 3) ? 1 : (i == 0 ? 0 : -(1LL << 31));
    if (!parse_int(f[i], lo, (1LL << 31) - 1, v[i])) {
      throw InputError(name, line.number,
                       fmt::format("field '{}' is not a valid integer: '{}'", kNames[i], f[i]));
    }
  }
  ScenRow row;
  if (!parse_double(f[8], row.optimal)) {
    throw InputError(name, line.number, fmt::format("field 'optimal' is not a number: '{}'", f[8]));
  }
  row.bucket = static_cast<int>(v[0]);
  row.map = std::string(f[1]);
  row.map_width = static_cast<int>(v[2]);
  row.map_height = static_cast<int>(v[3]);
  row.start = {static_cast<int>(v[4]), static_cast<int>(v[5])};
  row.goal = {static_cast<int>(v[6]), static_cast<int>(v[7])};
  row.line = line.number;
  return row;
}

Scenario parse_scen_lines(const std::vector<TextLine>& lines, const std::string& name) {
  std::size_t first = 0;
  while (first < lines.size() && lines[first].text.empty()) ++first;
  if (first == lines.size()) throw InputError(name, 0, "empty file");
  const auto head = split_fields(lines[first].text);
  double version = 0;
  if (head.size() != 2 || head[0] != "version" || !parse_double(head[1], version)) {
    throw InputError(name, lines[first].number,
                     fmt::format("expected 'version 1', got '{}'", lines[first].text));
  }
  Scenario scen{name, {}};
  for (std::size_t i = first + 1; i < lines.size(); ++i) {
    if (lines[i].text.empty()) continue;
    scen.rows.push_back(parse_row(lines[i], name));
  }
  return scen;
}

}  // namespace

Scenario parse_scen(std::istream& in, const std::string& name) {
  return parse_scen_lines(read_lines(in), name);
}

Scenario read_scen(const std::filesystem::path& file) {
  return parse_scen_lines(read_file_lines(file), file.string());
}

void write_scen(std::ostream& out, const std::vector<ScenRow>& rows) {
  out << "version 1\n";
  for (const auto& r : rows) {
    out << fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.8f}\n", r.bucket, r.map, r.map_width, r.map_height,
                       r.start.x, r.start.y, r.goal.x, r.goal.y, r.optimal);
  }
}

}  // namespace tracs
