#pragma once
// Minimal JSON output for the pose command: numbers that read back exactly (shortest round-trip
// form), strings escaped.
#include <Eigen/Geometry>
#include <ostream>
#include <string_view>

namespace articula::cli::json {

void number(std::ostream& out, double value);
void string(std::ostream& out, std::string_view value);
// A 4x4 row-major matrix as a list of four rows.
void matrix(std::ostream& out, const Eigen::Isometry3d& X);

}  // namespace articula::cli::json
