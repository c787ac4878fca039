#include "peer_command.hpp"

#include <array>
#include <stdexcept>
#include <string_view>

namespace tracs::harness {

namespace {

constexpr std::array<std::string_view, 6> kPlaceholders = {"map", "scen", "n", "seed", "time_limit", "out"};

bool safe_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("_./-+=:,@%").find(c) != std::string_view::npos;
}

std::string shell_word(const std::string& v) {
  bool safe = !v.empty();
  for (char c : v) safe = safe && safe_word_char(c);
  if (safe) return v;
  std::string q = "'";
  for (char c : v) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

bool placeholder_shaped(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!((c >= 'a' && c <= 'z') || c == '_')) return false;
  }
  return true;
}

// Calls name(n) for each {n} in tmpl with n made of [a-z_] (other braces, as in a shell
// `{ ...; }` group or an awk program, are text); everything else goes to text().
template <class OnText, class OnName>
void scan(const std::string& tmpl, OnText text, OnName name) {
  std::size_t i = 0;
  std::size_t from = 0;
  while (from < tmpl.size()) {
    const std::size_t open = tmpl.find('{', from);
    if (open == std::string::npos) break;
    const std::size_t close = tmpl.find('}', open);
    if (close == std::string::npos) break;
    const std::string inner = tmpl.substr(open + 1, close - open - 1);
    if (!placeholder_shaped(inner)) {
      from = open + 1;
      continue;
    }
    text(tmpl.substr(i, open - i));
    name(inner);
    i = from = close + 1;
  }
  text(tmpl.substr(i));
}

}  // namespace

PeerSpec parse_peer(const std::string& arg) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos) {
    throw std::invalid_argument("--peer expects NAME='COMMAND', got '" + arg + "'");
  }
  PeerSpec p{arg.substr(0, eq), arg.substr(eq + 1)};
  bool name_ok = !p.name.empty() && p.name != "tracs";
  for (char c : p.name) {
    name_ok = name_ok && (safe_word_char(c) && c != '/' && c != '=' && c != ',' && c != ':');
  }
  if (!name_ok) {
    throw std::invalid_argument("--peer name '" + p.name +
                                "' must be letters, digits, '_', '.', '-' and not 'tracs'");
  }
  if (p.command.find_first_not_of(" \t") == std::string::npos) {
    throw std::invalid_argument("--peer " + p.name + ": the command is empty");
  }
  bool has_out = false;
  scan(
      p.command, [](const std::string&) {},
      [&](const std::string& n) {
        bool known = false;
        for (auto k : kPlaceholders) known = known || n == k;
        if (!known) {
          throw std::invalid_argument("--peer " + p.name + ": unknown placeholder {" + n +
                                      "} (use {map} {scen} {n} {seed} {time_limit} {out})");
        }
        has_out = has_out || n == "out";
      });
  if (!has_out) {
    throw std::invalid_argument("--peer " + p.name + ": the command must write its plan to {out}");
  }
  return p;
}

std::string expand_command(const std::string& tmpl, const std::map<std::string, std::string>& values) {
  std::string out;
  scan(
      tmpl, [&](const std::string& t) { out += t; },
      [&](const std::string& n) {
        const auto it = values.find(n);
        out += it == values.end() ? "{" + n + "}" : shell_word(it->second);
      });
  return out;
}

}  // namespace tracs::harness
