#pragma once
// The command line: parses arguments, runs one command, maps errors to exit codes.
#include <iosfwd>
#include <span>
#include <string>

namespace articula::cli {

// Exit codes, everywhere: 0 success, 1 a negative answer (images differ), 2 bad input or usage,
// 3 an environment or internal failure (no GL context, unwritable output, disk full), and
// kInterrupted + N when a render stopped on signal N (the shell's convention: SIGINT gives 130).
enum ExitCode : int { kOk = 0, kNegative = 1, kBadInput = 2, kEnvironment = 3, kInterrupted = 128 };

// Runs articula with argv-style arguments (args[0] is the program name). Writes results to out
// and messages to err. Never throws.
int run(std::span<const std::string> args, std::ostream& out, std::ostream& err);

// What `main` does: run() on std::cout and std::cerr in a process that ignores SIGPIPE and
// SIGXFSZ (a closed pipe or a file-size limit is then a write error, EPIPE or EFBIG, handled where
// it happens, instead of a signal that kills the process and leaves temporaries), then checks
// stdout: a result that did not reach it (a full disk, /dev/full) is "articula: error: stdout:
// <reason>" and kEnvironment; a reader that went away (EPIPE) ends the run with kInterrupted +
// SIGPIPE (141, what the shell reports for a process SIGPIPE killed) and no message. A write
// error on stderr changes nothing: messages are best effort.
int runProcess(std::span<const std::string> args);

}  // namespace articula::cli
