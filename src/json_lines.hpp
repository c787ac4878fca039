// Line numbers for JSON error messages: nlohmann::json keeps no source positions, so when a
// value is found wrong we walk the (already valid) text again to the value's location.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tracs::detail {

// 1-based line where the value at the given path (object keys and array indices, e.g.
// {"agents", "3", "path"}) starts; the line of the deepest part found when the path is absent.
int json_line_of(std::string_view text, const std::vector<std::string>& path);

}  // namespace tracs::detail
