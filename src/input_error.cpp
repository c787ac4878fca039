#include "tracs/input_error.hpp"

namespace tracs {

namespace {
std::string format_where(const std::string& file, int line, const std::string& what) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
}
}  // namespace

InputError::InputError(std::string file, int line, const std::string& what)
    : std::runtime_error(format_where(file, line, what)), file_(std::move(file)), line_(line) {}

}  // namespace tracs
