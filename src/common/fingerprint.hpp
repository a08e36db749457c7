#pragma once
// FNV-1a, 64 bits, over bytes: a fingerprint that says "the same input" (the scene text, the
// meshes, the settings of a render), not a defence against forgery. FNV-1a's state is its value,
// so a fingerprint can be continued from a value taken earlier: Fingerprint(a.value()) fed with
// more bytes equals a fed with the same bytes.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace articula {

class Fingerprint {
 public:
  Fingerprint() = default;
  explicit Fingerprint(std::uint64_t value) : hash_(value) {}

  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * 0x100000001b3ULL;
  }
  void add(std::string_view text) { add(text.data(), text.size()); }
  template <class T>
  void add(const std::vector<T>& values) {
    add(values.data(), values.size() * sizeof(T));
  }
  void add(std::int64_t value) { add(&value, sizeof value); }

  std::uint64_t value() const { return hash_; }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

}  // namespace articula
