#include "plot_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

namespace tracs::cli {

namespace {
std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return (v && *v) ? std::string(v) : fallback;
}
}  // namespace

bool run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  // /usr/bin/python3 is Debian's, the one python3-matplotlib installs into.
  const std::string python = env_or("TRACS_PYTHON", "/usr/bin/python3");
  const std::filesystem::path dir = env_or("TRACS_PLOT_DIR", TRACS_PLOT_DIR);
  const std::string path = (dir / script).string();
  std::vector<std::string> argv_s = {python, path};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::cerr << "warning: cannot start " << python << " for " << script << '\n';
    return false;
  }
  if (pid == 0) {
    ::execv(python.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    std::cerr << "warning: figure script " << path
              << " failed (is python3-matplotlib installed?); CSV results are complete\n";
  }
  return ok;
}

}  // namespace tracs::cli
