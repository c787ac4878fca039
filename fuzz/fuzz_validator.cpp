// Arbitrary paths (any cell ids, any lengths, any robot count) straight into the validator:
// it must answer, never crash, and a plan it calls valid must be conflict-free by a naive check.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "tracs/validator.hpp"

namespace {

bool naive_conflict_free(const tracs::Solution& s) {
  std::size_t horizon = 0;
  for (const auto& p : s.paths) horizon = std::max(horizon, p.size());
  auto at = [&](std::size_t i, std::size_t t) {
    const auto& p = s.paths[i];
    return t < p.size() ? p[t] : p.back();  // stay: waits on its last cell
  };
  for (std::size_t t = 0; t < horizon; ++t) {
    for (std::size_t i = 0; i < s.paths.size(); ++i) {
      for (std::size_t j = i + 1; j < s.paths.size(); ++j) {
        if (at(i, t) == at(j, t)) return false;
        if (t > 0 && at(i, t) == at(j, t - 1) && at(j, t) == at(i, t - 1)) return false;
      }
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tracs::Grid grid(4, 3, {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0, 1});
  static const tracs::Instance inst{{0, 3, 11}, {3, 8, 6}};
  if (size < 1) return 0;
  tracs::Solution s;
  const std::size_t robots = data[0] % 5;  // sometimes the wrong count
  s.paths.resize(robots);
  std::size_t i = 1;
  for (std::size_t r = 0; r < robots && i < size; ++r) {
    const std::size_t len = data[i++] % 12;
    for (std::size_t t = 0; t < len && i < size; ++t) {
      s.paths[r].push_back(static_cast<tracs::Cell>(static_cast<std::int8_t>(data[i++])) % 14);
    }
  }
  const tracs::ValidationReport rep = tracs::validate_solution(grid, inst, s);
  if (rep.valid && (robots != inst.size() || !naive_conflict_free(s))) __builtin_trap();
  return 0;
}
