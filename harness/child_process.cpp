#include "child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <exception>
#include <iostream>
#include <thread>

namespace tracs::harness {

std::string to_string(ChildStatus s) {
  switch (s) {
    case ChildStatus::kExited:
      return "exited";
    case ChildStatus::kTimedOut:
      return "timeout";
    case ChildStatus::kSignaled:
      return "signaled";
    default:
      return "not_started";
  }
}

namespace {

using Clock = std::chrono::steady_clock;

// The running child's process group, for the signal handler below. Children live in their own
// groups (so a timeout kills exactly them), which also means a Ctrl-C at the terminal does not
// reach them: the harness forwards it, or an interrupted benchmark would leave its planner
// running. A signal handler can only see globals; this one holds no settings.
volatile sig_atomic_t g_child_group = 0;

extern "C" void forward_and_die(int sig) {
  if (g_child_group > 0) ::kill(-static_cast<pid_t>(g_child_group), SIGKILL);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_forwarding() {
  static const bool once = [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction sa {};
      sa.sa_handler = forward_and_die;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
    return true;
  }();
  (void)once;
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

bool drain_available(int fd, std::string& out) {
  char buf[65536];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) return true;  // nothing waiting now; the writer may send more
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;  // EOF (or an error): nothing more will come
    out.append(buf, static_cast<std::size_t>(got));
  }
}

namespace {

// Reaps pid, killing its process group at the deadline. read_fd (or -1) is drained meanwhile
// so a child writing a large result never blocks on a full pipe.
ChildResult wait_for(pid_t pid, int read_fd, Clock::time_point t0, Clock::time_point deadline) {
  g_child_group = pid;
  ChildResult r;
  bool killed = false;
  int status = 0;
  rusage usage{};
  // Bounded: each pass sleeps at most 50 ms and the deadline forces a kill; after SIGKILL the
  // kernel ends the group, so waitpid returns.
  for (;;) {
    if (!killed && Clock::now() >= deadline) {
      ::kill(-pid, SIGKILL);  // the whole group: a shell's grandchildren too
      ::kill(pid, SIGKILL);
      killed = true;
    }
    if (read_fd >= 0) {
      pollfd p{read_fd, POLLIN, 0};
      if (::poll(&p, 1, 50) > 0) {
        if (drain_available(read_fd, r.output)) continue;
        ::close(read_fd);  // EOF: the child closed its end (usually by exiting)
        read_fd = -1;
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const pid_t w = ::wait4(pid, &status, WNOHANG, &usage);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;
  }
  // A child that wrote its result after the last poll found the pipe empty, and then exited
  // before wait4, left the result in the pipe: read it now. (Under load this lost a stress
  // run's report: "garbled report from the planner child", its plan valid.)
  if (read_fd >= 0) {
    drain_available(read_fd, r.output);
    ::close(read_fd);
  }
  if (killed) ::kill(-pid, SIGKILL);  // stragglers that outlived the leader
  g_child_group = 0;
  r.wall_ms = ms_since(t0);
  r.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
  if (killed) {
    r.status = ChildStatus::kTimedOut;
  } else if (WIFEXITED(status)) {
    r.status = ChildStatus::kExited;
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.status = ChildStatus::kSignaled;
    r.signal = WTERMSIG(status);
  }
  return r;
}

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

ChildResult run_in_child(const std::function<void(std::string& out)>& work,
                         std::chrono::milliseconds timeout) {
  install_forwarding();
  int fds[2];
  if (::pipe(fds) != 0) return {};
  std::cout.flush();
  std::cerr.flush();
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return {};
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL);
    ::close(fds[0]);
    int code = 0;
    try {
      std::string out;
      work(out);
      write_all(fds[1], out);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      code = 3;
    }
    ::close(fds[1]);
    std::cerr.flush();
    ::_exit(code);  // no atexit handlers or static destructors of the parent's state
  }
  ::setpgid(pid, pid);  // also from the parent, so the group exists before any kill
  ::close(fds[1]);
  return wait_for(pid, fds[0], t0, t0 + timeout);
}

ChildResult run_shell(const std::string& command, std::chrono::milliseconds timeout,
                      const std::filesystem::path& log_file) {
  install_forwarding();
  std::cout.flush();
  std::cerr.flush();
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) return {};
  if (pid == 0) {
    ::setpgid(0, 0);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = log_file.empty() ? ::open("/dev/null", O_WRONLY)
                                     : ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (in >= 0) ::dup2(in, 0);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  return wait_for(pid, -1, t0, t0 + timeout);
}

}  // namespace tracs::harness
