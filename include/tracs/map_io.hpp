// MovingAI `.map` files (SPEC §1): free `.GSE`, blocked `@OTW`.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "tracs/grid.hpp"

namespace tracs {

// Largest map accepted; larger headers are errors, never allocations.
inline constexpr long long kMaxMapSide = 1'000'000;
inline constexpr long long kMaxMapCells = 1LL << 28;

// Throws InputError("name:line: ...") on any malformed content.
Grid parse_map(std::istream& in, const std::string& name);
Grid read_map(const std::filesystem::path& file);
void write_map(std::ostream& out, const Grid& grid);

}  // namespace tracs
