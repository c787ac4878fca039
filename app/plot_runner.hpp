// Figures are drawn by matplotlib scripts in scripts/plots (Debian's python3-matplotlib):
// the C++ side writes CSV, the script turns it into PNG.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tracs::cli {

// Runs `python3 scripts/plots/<script> args...`. Returns false (with a warning on stderr) when
// python3 or matplotlib is missing or the script fails; the CSV results stay valid either way.
// TRACS_PYTHON and TRACS_PLOT_DIR override the interpreter and the script folder.
bool run_plot_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace tracs::cli
