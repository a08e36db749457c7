#pragma once
// Checks on command-line values that CLI11's own validators get wrong.
#include <CLI/CLI.hpp>
#include <string>

namespace articula::cli {

// A finite number from lo to hi, else `message`. CLI::Range lets NaN through (every comparison
// with it is false): a NaN field of view reached GL as a broken projection, and a NaN
// --max-fraction called identical images "differ".
CLI::Validator finiteRange(double lo, double hi, std::string message);

}  // namespace articula::cli
