// Output files appear whole or not at all: content goes to a temporary file beside the target,
// which is renamed over it only after the writer finished without error.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace tracs {

// Throws std::runtime_error (with the path) when the file cannot be written.
void write_file_atomic(const std::filesystem::path& target, const std::function<void(std::ostream&)>& writer);

}  // namespace tracs
