#include "io/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/error.hpp"

namespace articula::io {

std::optional<std::filesystem::path> findProgram(std::string_view program, std::string_view searchPath) {
  const auto runnable = [](const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string_view::npos) {
    if (runnable(std::filesystem::path(program))) return std::filesystem::path(program);
    return std::nullopt;
  }
  for (std::size_t start = 0;;) {
    const std::size_t colon = searchPath.find(':', start);
    const std::string_view folder = searchPath.substr(start, colon == std::string_view::npos ? colon : colon - start);
    const std::filesystem::path candidate = std::filesystem::path(folder.empty() ? "." : folder) / program;
    if (runnable(candidate)) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    start = colon + 1;
  }
}

int writeAll(int fd, const std::uint8_t* data, std::size_t size) {
  // A write to a pipe whose reader is gone raises SIGPIPE in the writing thread, which would end
  // the process. Blocked, the signal stays pending instead and the write fails with EPIPE; the
  // pending signal this write raised is then taken back, so unblocking cannot deliver it.
  sigset_t pipeSignal, previous, pending;
  sigemptyset(&pipeSignal);
  sigaddset(&pipeSignal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSignal, &previous);
  sigemptyset(&pending);
  sigpending(&pending);
  const bool alreadyPending = sigismember(&pending, SIGPIPE) == 1;
  int error = 0;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  if (error == EPIPE && !alreadyPending) {
    const timespec now{};
    while (sigtimedwait(&pipeSignal, nullptr, &now) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return error;
}

namespace {

[[noreturn]] void cannotStart(std::string_view subsystem, const std::string& program, int error) {
  throw EnvironmentError(std::string(subsystem) + ": cannot start '" + program + "': " + std::strerror(error));
}

// An anonymous file in memory for a child's output: unlike a pipe it never fills up, so the child
// cannot block on it while articula is busy writing its input.
int memoryFile(const char* name) {
#ifdef __linux__
  return ::memfd_create(name, MFD_CLOEXEC);
#else
  (void)name;
  FILE* f = std::tmpfile();
  return f ? ::dup(::fileno(f)) : -1;
#endif
}

std::string tail(int fd, std::size_t limit) {
  struct stat info {};
  if (fd < 0 || ::fstat(fd, &info) != 0 || info.st_size <= 0) return {};
  const auto size = static_cast<std::size_t>(info.st_size);
  const std::size_t length = std::min(size, limit);
  std::string text(length, '\0');
  std::size_t done = 0;
  while (done < length) {
    const ssize_t n = ::pread(fd, text.data() + done, length - done, static_cast<off_t>(size - length + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  return text;
}

}  // namespace

ChildProcess::ChildProcess(const std::filesystem::path& program, const std::vector<std::string>& args,
                           std::string_view subsystem)
    : subsystem_(subsystem), program_(program.string()) {
  // Everything the child needs is made before the fork: after it, only async-signal-safe calls.
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int input[2] = {-1, -1};
  int report[2] = {-1, -1};  // the child's exec error, if any; closed by a successful exec
  if (::pipe2(input, O_CLOEXEC) != 0) cannotStart(subsystem_, program_, errno);
  if (::pipe2(report, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(input[0]);
    ::close(input[1]);
    cannotStart(subsystem_, program_, error);
  }
  stdout_ = memoryFile("articula-child-stdout");
  stderr_ = memoryFile("articula-child-stderr");
  const auto closeAll = [&] {
    for (int fd : {input[0], input[1], report[0], report[1], stdout_, stderr_})
      if (fd >= 0) ::close(fd);
    stdout_ = stderr_ = -1;
  };
  if (stdout_ < 0 || stderr_ < 0) {
    const int error = errno;
    closeAll();
    cannotStart(subsystem_, program_, error);
  }
#ifdef __linux__
  // A bigger pipe: a frame goes across in fewer round trips between the two processes.
  (void)::fcntl(input[1], F_SETPIPE_SZ, 1 << 20);
#endif
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    closeAll();
    cannotStart(subsystem_, program_, error);
  }
  if (pid == 0) {
    ::setpgid(0, 0);
#ifdef __linux__
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // articula died before the line above
#else
    (void)parent;
#endif
    struct sigaction standard {};
    standard.sa_handler = SIG_DFL;
    sigemptyset(&standard.sa_mask);
    for (int s : {SIGPIPE, SIGXFSZ, SIGINT, SIGTERM, SIGQUIT, SIGHUP, SIGUSR1}) ::sigaction(s, &standard, nullptr);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (::dup2(input[0], 0) >= 0 && ::dup2(stdout_, 1) >= 0 && ::dup2(stderr_, 2) >= 0)
      ::execv(program_.c_str(), argv.data());
    const int error = errno;
    ssize_t ignored = ::write(report[1], &error, sizeof error);
    (void)ignored;
    ::_exit(127);
  }
  pid_ = pid;
  ::close(input[0]);
  ::close(report[1]);
  stdin_ = input[1];
  int error = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &error, sizeof error)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  if (n > 0) {
    kill();
    ::close(stdout_);
    ::close(stderr_);
    stdout_ = stderr_ = -1;
    cannotStart(subsystem_, program_, error);
  }
}

ChildProcess::~ChildProcess() {
  if (!status_) kill();
  closeStdin();
  if (stdout_ >= 0) ::close(stdout_);
  if (stderr_ >= 0) ::close(stderr_);
}

void ChildProcess::closeStdin() {
  if (stdin_ >= 0) ::close(stdin_);
  stdin_ = -1;
}

bool ChildProcess::write(std::span<const std::uint8_t> bytes) {
  if (stdin_ < 0) return false;
  const int error = writeAll(stdin_, bytes.data(), bytes.size());
  if (error == EPIPE) return false;
  if (error != 0)
    throw EnvironmentError(subsystem_ + ": cannot write to '" + program_ + "': " + std::strerror(error));
  return true;
}

std::string ChildProcess::Status::text() const {
  return exited ? "exit status " + std::to_string(code) : "killed by signal " + std::to_string(signal);
}

ChildProcess::Status ChildProcess::wait() {
  closeStdin();
  if (status_) return *status_;
  int raw = 0;
  while (::waitpid(pid_, &raw, 0) < 0 && errno == EINTR) {
  }
  Status s;
  s.exited = WIFEXITED(raw);
  s.code = s.exited ? WEXITSTATUS(raw) : 0;
  s.signal = WIFSIGNALED(raw) ? WTERMSIG(raw) : 0;
  status_ = s;
  return s;
}

void ChildProcess::kill() {
  if (status_ || pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  wait();
}

std::string ChildProcess::output(std::size_t limit) const { return tail(stdout_, limit); }
std::string ChildProcess::errorOutput(std::size_t limit) const { return tail(stderr_, limit); }

}  // namespace articula::io
