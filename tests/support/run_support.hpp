#pragma once
// What the end-to-end tests share (tests/commands without a GL context, tests/cli with one):
// running a shell command or the real articula executable, a fresh folder in the build tree for
// its output, and the reliability tests' scene and render command line (paths from paths.hpp).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "support/paths.hpp"

namespace articula::test {

struct ShellResult {
  int exitCode = -1;   // 128 + the signal when the command was killed; -1 if the shell did not start
  std::string output;  // what the command wrote to stdout (redirect stderr in the command to get it)
};

inline ShellResult capture(const std::string& command) {
  ShellResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  if (status == -1) return r;  // the shell's status was lost
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
  return r;
}

// Runs `command` with stderr merged into stdout; returns its exit code and, if asked, the output.
inline int runShell(const std::string& command, std::string* output = nullptr) {
  ShellResult r = capture(command + " 2>&1");
  if (output) *output = std::move(r.output);
  return r.exitCode;
}

// An empty folder <build>/<group>/<name> (removed first if it exists), canonical so
// that it matches the paths articula prints.
inline std::filesystem::path freshDir(const std::string& group, const std::string& name) {
  const std::filesystem::path dir = binaryPath(group) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return std::filesystem::canonical(dir);
}

// The names in `dir`, sorted; none if it does not exist.
inline std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// What a run of articula gave back.
struct Outcome {
  int exitCode = -1;
  std::string out, err;
};

// The real executable through the shell: `env` goes before it, `args` after; stderr is captured,
// stdout dropped. Under LeakSanitizer (the asan preset) the child's list of suppressions, printed
// at exit, would follow the message: it is turned off.
inline Outcome runExecutable(const std::string& args, const std::string& env = "") {
  const ShellResult r =
      capture("LSAN_OPTIONS=\"${LSAN_OPTIONS:+$LSAN_OPTIONS:}print_suppressions=0\" " + env +
              " " + articulaExe() + " " + args + " 2>&1 >/dev/null");
  Outcome o;
  o.exitCode = r.exitCode;
  o.err = r.output;
  return o;
}

// Every byte of a file, as a string; empty if it cannot be read.
inline std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Starts the real executable with `args` (the words after its name) as a child process, without
// a shell, so that the test can signal it; returns its pid, for kill() and waitpid(). stdoutFd
// and stderrFd, when not -1, become its stdout and stderr.
inline pid_t startExecutable(const std::vector<std::string>& args, int stdoutFd = -1, int stderrFd = -1) {
  // Everything the child needs is made before the fork: a forked child of a threaded process may
  // only exec.
  std::vector<std::string> words{articulaExe()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child == 0) {
    if (stdoutFd >= 0) ::dup2(stdoutFd, STDOUT_FILENO);
    if (stderrFd >= 0) ::dup2(stderrFd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return child;
}

// A valid scene of the reliability tests' own (built-in shapes, frames 0-60), so that the examples
// in scenes/ can change without changing those tests.
inline std::filesystem::path arm() {
  static const std::filesystem::path file =
      std::filesystem::canonical(sourcePath("tests/data/scenes/reliability_arm.yaml"));
  return file;
}

// `articula render` of arm() at 160x120, quiet, into `pattern`.
inline std::string renderArgs(const std::filesystem::path& pattern, const std::string& frames,
                              const std::string& extra = "") {
  return "render " + arm().string() + " --size 160x120 -q --frames " + frames + " -o " +
         pattern.string() + " " + extra;
}

}  // namespace articula::test
