// Line-oriented reading shared by the file parsers: CRLF and trailing blanks are tolerated.
#pragma once

#include <filesystem>
#include <fstream>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace tracs {

struct TextLine {
  int number;        // 1-based line number in the file
  std::string text;  // without '\r' and trailing blanks
};

// Reads every line of a stream; the name is only used for error messages.
std::vector<TextLine> read_lines(std::istream& in);
// Opens a file for binary reading; throws InputError(file, 0, ...) for a directory, a missing
// file or one that cannot be opened. Every file parser opens its input through this.
std::ifstream open_input_file(const std::filesystem::path& file);
// open_input_file + read_lines.
std::vector<TextLine> read_file_lines(const std::filesystem::path& file);

// Strict integer parsing: the whole token must be a number in [lo, hi].
bool parse_int(std::string_view token, long long lo, long long hi, long long& out);
bool parse_double(std::string_view token, double& out);
// Splits on tabs when the line has one (MovingAI .scen), else on runs of blanks.
std::vector<std::string_view> split_fields(std::string_view line);

}  // namespace tracs
