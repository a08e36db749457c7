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

}  // namespace articula::cli
