#include "cli/option_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace articula::cli {

CLI::Validator finiteRange(double lo, double hi, std::string message) {
  return CLI::Validator(
      [lo, hi, message](const std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0' && std::isfinite(v) && v >= lo && v <= hi ? std::string() : message;
      },
      (std::ostringstream() << lo << '-' << hi).str());
}

}  // namespace articula::cli
