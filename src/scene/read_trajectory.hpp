#pragma once
// Internal to the scene module: recorded joint trajectories read from their own files, CSV
// (a header 'time,<joint names...>', one sample a row) or the JSON form of ROS
// trajectory_msgs/JointTrajectory (joint_names, points[].positions, points[].time_from_start).
// Values are SI (seconds, radians, metres) whatever the scene's units. Errors are located in the
// trajectory file: line and column for CSV, the point index and joint for JSON (whose parser
// keeps no line numbers past a syntax error).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/diagnostics.hpp"

namespace articula::scene::detail {

struct Trajectory {
  std::string file;                          // as messages name it
  bool csv = true;                           // else JSON
  std::vector<std::string> joints;           // column names, in the file's order
  std::vector<SourceLocation> jointWhere;    // CSV: the header cell; JSON: the file
  std::vector<double> times;                 // s, strictly increasing
  std::vector<std::vector<double>> values;   // values[joint][sample]
  std::vector<int> sampleLine;               // CSV: the row's line; JSON: 0
  std::vector<std::vector<int>> cellColumn;  // CSV: [sample][joint] the cell's column

  // Where a value is, and how a message names it ("points[3].positions[1]" for JSON).
  SourceLocation where(std::size_t sample, std::size_t joint) const;
  std::string label(std::size_t sample, std::size_t joint) const;
};

// Reads a trajectory file, CSV or JSON by its extension. Records every error found into
// diagnostics (each located as above) and returns nullopt after any.
std::optional<Trajectory> readTrajectoryFile(const std::filesystem::path& path, const std::string& shownName,
                                             std::vector<Diagnostic>& diagnostics);

}  // namespace articula::scene::detail
