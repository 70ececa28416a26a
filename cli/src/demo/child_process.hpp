#pragma once
// The processes `duo demo` starts: each child's stdout and stderr go to its own log file, and
// the demo reaps it with wait4 so the report can give its exit code and peak memory.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace duo::cli::demo {

//! How a child ended: its exit code (128 + signal when killed) and peak RSS from rusage.
struct ChildExit {
  int code{-1};
  double max_rss_mb{0};
};

class ChildProcess {
 public:
  //! Called with each line the child writes to stdout, from a reader thread (when set, stdout
  //! goes through a pipe and is copied to the log; otherwise straight to the log file).
  using LineHandler = std::function<void(const std::string& line)>;

  //! Starts `argv` (argv[0] a path). The child gets its own process group, so a Ctrl-C at the
  //! terminal reaches only the demo, which then stops its children in order, and it is sent
  //! SIGTERM if the demo dies without stopping it. Throws std::runtime_error.
  //! `realtime_priority` > 0 runs the whole process under SCHED_FIFO at it (every thread it
  //! starts inherits it), as systemd's CPUSchedulingPolicy=fifo does; the caller checks that
  //! the system allows it (realtime_allowed).
  ChildProcess(std::string name, std::vector<std::string> argv, const std::filesystem::path& log,
               LineHandler on_stdout_line = {}, int realtime_priority = 0);
  ~ChildProcess();  // kills and reaps a child still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  //! Reaps the child if it has ended; true while it runs.
  bool running();
  void signal(int sig);
  //! Waits up to `timeout` for the child to end.
  std::optional<ChildExit> wait(std::chrono::milliseconds timeout);
  const std::optional<ChildExit>& exit() const { return exit_; }

 private:
  bool reap(bool block);

  std::string name_;
  pid_t pid_{-1};
  int stdout_pipe_{-1};
  std::thread reader_;
  std::optional<ChildExit> exit_;
};

//! Whether this process may put a thread under SCHED_FIFO (tried once on a probe thread; the
//! answer is kept).
bool realtime_allowed();

//! Stops every child still running, one at a time in the order given (callers pass consumers
//! before producers): SIGTERM, then SIGKILL if it is still there after `grace`, and only then
//! the next one.
void stop_all(const std::vector<ChildProcess*>& children, std::chrono::milliseconds grace);

}  // namespace duo::cli::demo
