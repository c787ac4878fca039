#include "tracs/text_lines.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

#include "tracs/input_error.hpp"

namespace tracs {

std::vector<TextLine> read_lines(std::istream& in) {
  std::vector<TextLine> lines;
  std::string s;
  int number = 0;
  while (std::getline(in, s)) {
    ++number;
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
    lines.push_back({number, std::move(s)});
  }
  return lines;
}

std::ifstream open_input_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file.string(), 0, "is a directory, not a file");
  }
  if (!std::filesystem::exists(file, ec)) throw InputError(file.string(), 0, "no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "cannot open file for reading");
  return in;
}

std::vector<TextLine> read_file_lines(const std::filesystem::path& file) {
  std::ifstream in = open_input_file(file);
  return read_lines(in);
}

bool parse_int(std::string_view token, long long lo, long long hi, long long& out) {
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (*first == '+') ++first;
  long long v = 0;
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || v < lo || v > hi) return false;
  out = v;
  return true;
}

bool parse_double(std::string_view token, double& out) {
  if (token.empty()) return false;
  double v = 0;
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  const bool tabs = line.find('\t') != std::string_view::npos;
  std::size_t i = 0;
  while (i < line.size()) {
    if (tabs) {
      const std::size_t j = line.find('\t', i);
      const std::size_t end = j == std::string_view::npos ? line.size() : j;
      out.push_back(line.substr(i, end - i));
      if (j == std::string_view::npos) break;
      i = j + 1;
      if (i == line.size()) out.push_back({});
    } else {
      while (i < line.size() && line[i] == ' ') ++i;
      if (i == line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ') ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

}  // namespace tracs
