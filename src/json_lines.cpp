#include "json_lines.hpp"

#include <cstring>

namespace tracs::detail {

namespace {

// A forward scanner over valid JSON text that counts newlines as it goes.
class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}

  int line() const { return line_; }
  bool at(char c) {
    blank();
    return i_ < s_.size() && s_[i_] == c;
  }
  void take() { ++i_; }

  void blank() {
    while (i_ < s_.size() && std::strchr(" \t\r\n", s_[i_]) != nullptr && s_[i_] != '\0') {
      if (s_[i_] == '\n') ++line_;
      ++i_;
    }
  }

  // The raw text of a string (escapes kept): keys we look for are plain ASCII.
  std::string_view string() {
    blank();
    const std::size_t begin = ++i_;
    while (i_ < s_.size() && s_[i_] != '"') i_ += s_[i_] == '\\' ? 2 : 1;
    const std::string_view out = s_.substr(begin, i_ - begin);
    ++i_;
    return out;
  }

  // Skips one value without recursion, so deep nesting cannot overflow the stack.
  void skip_value() {
    int depth = 0;
    do {
      blank();
      if (i_ >= s_.size()) return;
      const char c = s_[i_];
      if (c == '"') {
        string();
      } else if (c == '{' || c == '[') {
        ++depth;
        ++i_;
      } else if (c == '}' || c == ']') {
        --depth;
        ++i_;
      } else if (c == ',' || c == ':') {
        ++i_;
      } else {
        while (i_ < s_.size() && std::strchr(",]}: \t\r\n", s_[i_]) == nullptr) ++i_;
      }
    } while (depth > 0);
  }

  // Moves to the member `key` of the object here; false when absent.
  bool enter_member(std::string_view key) {
    if (!at('{')) return false;
    take();
    while (!at('}') && i_ < s_.size()) {
      const std::string_view k = string();
      if (!at(':')) return false;
      take();
      if (k == key) {
        blank();
        return true;
      }
      skip_value();
      if (at(',')) take();
    }
    return false;
  }

  // Moves to element `index` of the array here; false when absent.
  bool enter_element(std::size_t index) {
    if (!at('[')) return false;
    take();
    for (std::size_t k = 0; k < index; ++k) {
      if (at(']')) return false;
      skip_value();
      if (!at(',')) return false;
      take();
    }
    blank();
    return !at(']');
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
  int line_ = 1;
};

bool is_index(const std::string& token) {
  return !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

int json_line_of(std::string_view text, const std::vector<std::string>& path) {
  Scanner scan(text);
  scan.blank();
  for (const std::string& token : path) {
    const int before = scan.line();
    const bool found =
        is_index(token) && scan.at('[') ? scan.enter_element(std::stoull(token)) : scan.enter_member(token);
    if (!found) return before;
  }
  return scan.line();
}

}  // namespace tracs::detail
