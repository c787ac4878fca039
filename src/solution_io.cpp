#include "tracs/solution_io.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

#include "solution_formats.hpp"
#include "tracs/input_error.hpp"
#include "tracs/text_lines.hpp"

namespace tracs {

SolutionFile parse_solution(std::istream& in, const std::string& name, const Grid& grid) {
  // The first non-blank character decides: '{' is JSON, anything else the text format.
  // Leading blank lines are consumed here but still counted, so error lines stay right.
  char c = 0;
  int newlines = 0;
  while (in.get(c) && (c == ' ' || c == '\t' || c == '\r' || c == '\n')) newlines += c == '\n';
  if (!in) throw InputError(name, 0, "empty file");
  in.unget();
  if (c == '{') {
    std::string text(static_cast<std::size_t>(newlines), '\n');
    text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return detail::parse_solution_json(text, name, grid);
  }
  return detail::parse_solution_text(in, name, grid, newlines);
}

SolutionFile read_solution(const std::filesystem::path& file, const Grid& grid) {
  std::ifstream in = open_input_file(file);
  return parse_solution(in, file.string(), grid);
}

}  // namespace tracs
