// Every benchmark run, TRACS's own included, happens in a forked child in its own process
// group: one code path gives every planner the same timeout (kill the whole group) and the
// same peak-RSS figure (wait4 rusage).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

namespace tracs::harness {

enum class ChildStatus {
  kExited,    // ended by itself; see exit_code
  kTimedOut,  // still running at the deadline; its process group was killed
  kSignaled,  // killed by a signal it did not get from us (crash, OOM killer)
  kNotStarted,
};
std::string to_string(ChildStatus s);

struct ChildResult {
  ChildStatus status = ChildStatus::kNotStarted;
  int exit_code = -1;    // when kExited
  int signal = 0;        // when kSignaled
  double wall_ms = 0.0;  // fork to reap
  double peak_rss_mb = 0.0;
  std::string output;  // what the child wrote to its result pipe (run_in_child only)
};

// Runs work() in a forked child and returns what it wrote to `out` (its result channel, a pipe
// to the parent). The child exits 0 when work returns normally, 3 when it throws (the message
// goes to stderr). The caller must be single-threaded at this point (fork).
ChildResult run_in_child(const std::function<void(std::string& out)>& work,
                         std::chrono::milliseconds timeout);

// Appends to `out` what the pipe `fd` holds now, without waiting; false once its writer has
// closed it (EOF) or it failed, true when it may send more.
bool drain_available(int fd, std::string& out);

// Runs `/bin/sh -c command` with stdout and stderr appended to log_file (or discarded when
// empty), stdin from /dev/null.
ChildResult run_shell(const std::string& command, std::chrono::milliseconds timeout,
                      const std::filesystem::path& log_file);

}  // namespace tracs::harness
