#include "tracs/solution.hpp"

namespace tracs {

std::string_view to_string(Variant v) { return v == Variant::kStay ? "stay" : "vanish"; }

std::optional<Variant> parse_variant(std::string_view s) {
  if (s == "stay") return Variant::kStay;
  if (s == "vanish") return Variant::kVanish;
  return std::nullopt;
}

}  // namespace tracs
