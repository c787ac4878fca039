// The one error type for bad input files: its message reads `file:line: what is wrong`.
#pragma once

#include <stdexcept>
#include <string>

namespace tracs {

class InputError : public std::runtime_error {
 public:
  // line 0 means the error concerns the file as a whole (missing, empty).
  InputError(std::string file, int line, const std::string& what);

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace tracs
