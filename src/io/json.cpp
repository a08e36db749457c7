#include "io/json.hpp"

#include <charconv>
#include <cmath>

namespace articula::io::json {

void number(std::ostream& out, double value) {
  if (!std::isfinite(value)) {  // not representable in JSON; validation keeps these out
    out << "null";
    return;
  }
  if (value == 0.0) value = 0.0;  // -0 reads back equal but looks like a sign error
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

void string(std::ostream& out, std::string_view value) {
  out << '"';
  for (const char c : value) {
    switch (c) {
      case '"': out << "\\\""; break;
      case '\\': out << "\\\\"; break;
      case '\n': out << "\\n"; break;
      case '\t': out << "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          const char* hex = "0123456789abcdef";
          out << "\\u00" << hex[(c >> 4) & 0xf] << hex[c & 0xf];
        } else {
          out << c;
        }
    }
  }
  out << '"';
}

void matrix(std::ostream& out, const Eigen::Isometry3d& X) {
  matrix(out, Eigen::Ref<const Eigen::MatrixXd>(X.matrix()));
}

void matrix(std::ostream& out, const Eigen::Ref<const Eigen::MatrixXd>& m) {
  out << '[';
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out << (r ? ", [" : "[");
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      if (c) out << ", ";
      number(out, m(r, c));
    }
    out << ']';
  }
  out << ']';
}

}  // namespace articula::io::json
