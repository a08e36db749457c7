#pragma once
// What the end-to-end tests share: running a shell command (the real articula executable,
// ARTICULA_EXE) and a fresh folder in the build tree for its output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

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

// An empty folder ARTICULA_BINARY_DIR/<group>/<name> (removed first if it exists), canonical so
// that it matches the paths articula prints.
inline std::filesystem::path freshDir(const std::string& group, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(ARTICULA_BINARY_DIR) / group / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return std::filesystem::canonical(dir);
}

}  // namespace articula::test
