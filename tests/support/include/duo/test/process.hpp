#pragma once
// Real child processes for integration tests: spawn, read their output, signal, reap.

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace duo::test {

//! A child process with stdout and stderr captured to files. The destructor kills (SIGKILL)
//! and reaps a child still running, so a failing test leaves nothing behind.
class Process {
 public:
  //! Starts `argv[0]` (a path) with `argv`, the parent's environment plus `env`; unless one of
  //! them sets DUO_ENVIRONMENT_FILE, it names a file that does not exist, so no test program
  //! reads the machine's /etc/duo/environment.
  Process(std::vector<std::string> argv, std::map<std::string, std::string> env = {});
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void signal(int sig);
  //! Waits for exit up to `timeout`; the exit code (128+signal when killed), or nullopt.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  std::string out() const;  // everything written to stdout so far
  std::string err() const;  // everything written to stderr so far
  //! Writes to the child's stdin (a pipe), then optionally closes it.
  void write_stdin(const std::string& text, bool close = false);

 private:
  pid_t pid_{-1};
  std::optional<int> exit_code_;
  std::string out_path_, err_path_;
  int stdin_fd_{-1};
};

//! Runs a program to completion (with a deadline) and returns exit code, stdout, stderr.
struct RunResult {
  int exit_code{-1};
  std::string out, err;
};
RunResult run(std::vector<std::string> argv, std::chrono::milliseconds timeout,
              std::map<std::string, std::string> env = {});

//! `err` without the line a program logs at start when DDS Security is off ("DDS Security is
//! OFF: ..."), for the tests of what else it says on stderr (a refusal's one line).
std::string without_security_off(const std::string& err);

//! Path of a program built into build/bin.
std::string bin(const std::string& name);

}  // namespace duo::test
