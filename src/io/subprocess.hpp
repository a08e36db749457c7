#pragma once
// Another program run as a child process from an argument vector (no shell), fed through a pipe on
// its stdin: the video writer's ffmpeg. Also the SIGPIPE-proof write that the video writer and the
// frame stream on stdout share.
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace articula::io {

// Where execvp would find `program` on `searchPath` (PATH's form: folders separated by ':', an
// empty entry meaning the current folder): the first folder's regular file of that name that this
// process may execute. A program named with a '/' is taken as it is, if executable. Nothing when
// none is found.
std::optional<std::filesystem::path> findProgram(std::string_view program, std::string_view searchPath);

// Writes all `size` bytes to fd, retrying after EINTR and short writes. Returns 0, or the errno of
// the failed write: EPIPE when the reading end is closed. Never raises SIGPIPE, whatever the
// process's disposition: the signal is blocked in this thread around the write and, when this
// write raised it, taken back before unblocking.
int writeAll(int fd, const std::uint8_t* data, std::size_t size);

// A running child process: its stdin is a pipe written by write(), its stdout and stderr are kept
// in memory (anonymous files) for output() and errorOutput(). It runs in a process group of its
// own, so that a Ctrl-C on the terminal reaches only articula, which then stops it; with an empty
// signal mask and the default signal dispositions; and on Linux it is killed if articula dies.
class ChildProcess {
 public:
  // Starts `program` (a path, found by findProgram) with `args` (args[0] is the name it sees).
  // Throws EnvironmentError("<subsystem>: cannot start '<program>': <reason>") when the pipe or
  // the fork fails or the program cannot be executed.
  ChildProcess(const std::filesystem::path& program, const std::vector<std::string>& args,
               std::string_view subsystem);
  ~ChildProcess();  // a child still running is killed (SIGKILL) and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes bytes to the child's stdin; false when the child has closed it (it exited or failed:
  // wait() says how). Throws EnvironmentError on any other write error.
  bool write(std::span<const std::uint8_t> bytes);

  // How the child ended.
  struct Status {
    bool exited = false;  // true: it exited with `code`; false: a signal ended it
    int code = 0;
    int signal = 0;
    bool success() const { return exited && code == 0; }
    std::string text() const;  // "exit status 1", "killed by signal 9"
  };
  // Closes its stdin (end of input) and waits for it to end. Called once; later calls return the
  // same status.
  Status wait();
  // Ends it now (SIGKILL) and reaps it.
  void kill();

  // What the child wrote to stdout / stderr so far (at most the last `limit` bytes).
  std::string output(std::size_t limit = 1 << 20) const;
  std::string errorOutput(std::size_t limit = 1 << 16) const;

 private:
  void closeStdin();
  std::string subsystem_;
  std::string program_;
  pid_t pid_ = -1;
  int stdin_ = -1;
  int stdout_ = -1;
  int stderr_ = -1;
  std::optional<Status> status_;
};

}  // namespace articula::io
