#pragma once
// A size limit that an environment variable may raise (ARTICULA_MAX_SCENE_BYTES,
// ARTICULA_MAX_IMAGE_PIXELS; docs/RELIABILITY.md, "Limits").
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/error.hpp"

namespace articula {

// The variable's value when it is set (a whole number from 1 to most, plain decimal digits),
// else fallback. Throws InputError("<variable>='<value>' is not a number of <unit> from 1 to
// <most>") for any other value: a bad setting is bad input, not the file's fault.
inline std::uint64_t limitFromEnvironment(const char* variable, std::uint64_t fallback, std::uint64_t most,
                                          std::string_view unit) {
  const char* value = std::getenv(variable);
  if (value == nullptr) return fallback;
  const std::string given(value);
  errno = 0;
  const unsigned long long n = std::strtoull(given.c_str(), nullptr, 10);
  if (given.empty() || given.find_first_not_of("0123456789") != std::string::npos || errno != 0 || n < 1 ||
      n > most)
    throw InputError(std::string(variable) + "='" + given + "' is not a number of " + std::string(unit) +
                     " from 1 to " + std::to_string(most));
  return n;
}

}  // namespace articula
