#include "child_process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace duo::cli::demo {
namespace {

int decode_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// Copies the child's stdout to its log line by line and hands each line on.
void pump_lines(int fd, int log_fd, const ChildProcess::LineHandler& on_line) {
  std::string pending;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    [[maybe_unused]] const ssize_t w = ::write(log_fd, buf, static_cast<std::size_t>(n));
    pending.append(buf, static_cast<std::size_t>(n));
    std::size_t nl;
    while ((nl = pending.find('\n')) != std::string::npos) {
      on_line(pending.substr(0, nl));
      pending.erase(0, nl + 1);
    }
  }
  if (!pending.empty()) on_line(pending);
  ::close(fd);
  ::close(log_fd);
}

}  // namespace

ChildProcess::ChildProcess(std::string name, std::vector<std::string> argv,
                           const std::filesystem::path& log, LineHandler on_stdout_line,
                           int realtime_priority)
    : name_(std::move(name)) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  if (::access(argv[0].c_str(), X_OK) != 0) {
    throw std::runtime_error(name_ + ": cannot run " + argv[0] + " (" + std::strerror(errno) +
                             "); is it built?");
  }
  // O_APPEND keeps the lines of stdout and stderr whole when both write to the one file.
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    throw std::runtime_error(name_ + ": cannot open log " + log.string() + ": " +
                             std::strerror(errno));
  }
  int out_pipe[2] = {-1, -1};
  if (on_stdout_line && ::pipe2(out_pipe, O_CLOEXEC) != 0) {
    ::close(log_fd);
    throw std::runtime_error(name_ + ": pipe failed: " + std::strerror(errno));
  }
  // Everything the child needs is built before fork: between fork and exec only
  // async-signal-safe calls are allowed (another thread may hold the allocator's lock).
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  sigset_t none;
  sigemptyset(&none);
  sched_param fifo{};
  fifo.sched_priority = realtime_priority;
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(log_fd);
    throw std::runtime_error(name_ + ": fork failed: " + std::strerror(errno));
  }
  if (pid_ == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the demo died before the prctl
    const int null_in = ::open("/dev/null", O_RDONLY);
    ::dup2(null_in, STDIN_FILENO);
    ::dup2(on_stdout_line ? out_pipe[1] : log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    // A child inherits the signal mask of the thread that forked: make sure SIGINT/SIGTERM
    // reach the program's own handlers.
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    // Before exec, so every thread the program starts inherits it (a plain system call).
    if (realtime_priority > 0) ::sched_setscheduler(0, SCHED_FIFO, &fifo);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also from the parent, so it holds before either side runs on
  if (on_stdout_line) {
    ::close(out_pipe[1]);
    stdout_pipe_ = out_pipe[0];
    reader_ = std::thread(pump_lines, stdout_pipe_, log_fd, on_stdout_line);
  } else {
    ::close(log_fd);
  }
}

ChildProcess::~ChildProcess() {
  if (!exit_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    reap(true);
  }
  if (reader_.joinable()) reader_.join();  // the pipe closes when the child is gone
}

bool ChildProcess::reap(bool block) {
  if (exit_) return true;
  int status = 0;
  rusage usage{};
  pid_t r;
  do {
    r = ::wait4(pid_, &status, block ? 0 : WNOHANG, &usage);
  } while (r < 0 && errno == EINTR);
  if (r != pid_) return false;
  // ru_maxrss is in kilobytes on Linux.
  exit_ = ChildExit{decode_status(status), static_cast<double>(usage.ru_maxrss) / 1024.0};
  return true;
}

bool ChildProcess::running() { return !reap(false); }

void ChildProcess::signal(int sig) {
  if (!running()) return;
  ::kill(pid_, sig);
}

std::optional<ChildExit> ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    // Polling wait4 (no SIGCHLD handler: the common signal handling owns the signals).
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (reader_.joinable()) reader_.join();
  return exit_;
}

bool realtime_allowed() {
  static const bool allowed = [] {
    bool ok = false;
    std::thread probe([&] {
      sched_param p{};
      p.sched_priority = 1;
      ok = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    });
    probe.join();
    return ok;
  }();
  return allowed;
}

void stop_all(const std::vector<ChildProcess*>& children, std::chrono::milliseconds grace) {
  // One at a time: a consumer is gone before its producer is signalled (a bridge releases the
  // wheels over the simulator's pty while the simulator still answers).
  for (auto* c : children) {
    c->signal(SIGTERM);
    if (!c->wait(grace)) {
      c->signal(SIGKILL);
      c->wait(std::chrono::seconds(5));
    }
  }
}

}  // namespace duo::cli::demo
