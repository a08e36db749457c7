#include "scene/diagnostics.hpp"

#include <algorithm>
#include <sstream>

namespace articula::scene {
namespace {

std::string_view lineOf(std::string_view text, int line) {
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) return {};
    start = nl + 1;
  }
  std::size_t end = text.find('\n', start);
  if (end == std::string_view::npos) end = text.size();
  std::string_view result = text.substr(start, end - start);
  if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
  return result;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string formatDiagnostics(std::string_view fileName, std::string_view text,
                              const std::vector<Diagnostic>& diagnostics) {
  std::ostringstream out;
  for (const Diagnostic& d : diagnostics) {
    out << fileName;
    if (d.where.line > 0) out << ':' << d.where.line << ':' << d.where.column;
    out << ": error: " << d.message << '\n';
    if (d.where.line > 0) {
      const std::string_view source = lineOf(text, d.where.line);
      const std::string number = std::to_string(d.where.line);
      out << ' ' << number << " | " << source << '\n';
      out << ' ' << std::string(number.size(), ' ') << " | ";
      // Keep tabs so the caret lines up under the column in a terminal.
      for (int c = 1; c < d.where.column && static_cast<std::size_t>(c - 1) < source.size(); ++c)
        out << (source[static_cast<std::size_t>(c - 1)] == '\t' ? '\t' : ' ');
      out << "^\n";
    }
    for (const std::string& note : d.notes) out << fileName << ": note: " << note << '\n';
  }
  return out.str();
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::string::npos;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  // A typo changes a few letters; beyond a third of the word it is another word.
  const std::size_t limit = std::max<std::size_t>(1, (word.size() + 2) / 3);
  return bestDistance <= limit ? best : std::string{};
}

}  // namespace articula::scene
