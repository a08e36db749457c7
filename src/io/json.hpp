#pragma once
// Minimal JSON output (the pose and gl-info commands, the render's sidecars): numbers that read
// back exactly (shortest round-trip form), strings escaped.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ostream>
#include <string_view>

namespace articula::io::json {

void number(std::ostream& out, double value);
void string(std::ostream& out, std::string_view value);
// A 4x4 row-major matrix as a list of four rows.
void matrix(std::ostream& out, const Eigen::Isometry3d& X);
// Any matrix, row-major, as a list of its rows.
void matrix(std::ostream& out, const Eigen::Ref<const Eigen::MatrixXd>& m);

}  // namespace articula::io::json
