#include "scene/diagnostics.hpp"

#include "scene/input_text.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

namespace articula::scene {

std::string_view sourceLine(std::string_view text, int line) {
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

namespace {

bool isUtf8Continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// Text from the file as it may be printed to a terminal: control characters (an escape sequence
// in a hostile file, a newline inside a quoted key) are shown as \xNN, never sent as they are.
std::string printable(std::string_view text, bool keepTabs) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && !(keepTabs && c == '\t')) || u == 0x7F) {
      static const char* const kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xF];
    } else {
      out += c;
    }
  }
  return out;
}

// The edit distance of a and b when it is at most bound, else bound + 1, for lengths that differ
// by at most bound: only the diagonal band |i - j| <= bound can hold a distance that small, and
// the rows stop once every entry in the band is over the bound. `cells` counts the entries
// computed.
std::size_t editDistanceAtMost(std::string_view a, std::string_view b, std::size_t bound,
                               std::size_t& cells) {
  const std::size_t over = bound + 1;
  std::vector<std::size_t> row(b.size() + 1, over);
  for (std::size_t j = 0; j <= std::min(b.size(), bound); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    const std::size_t from = i > bound ? i - bound : 1;
    const std::size_t to = std::min(b.size(), i + bound);
    std::size_t diagonal = row[from - 1];
    row[from - 1] = from == 1 && i <= bound ? i : over;
    std::size_t rowMin = row[from - 1];
    for (std::size_t j = from; j <= to; ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({std::min(above, over) + 1, row[j - 1] + 1,
                         diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      row[j] = std::min(row[j], over);
      diagonal = above;
      rowMin = std::min(rowMin, row[j]);
    }
    cells += to - from + 1;
    if (rowMin > bound) return over;
  }
  return std::min(row[b.size()], over);
}

// The text of a file named by a diagnostic, nullopt when it cannot be read.
std::optional<std::string> readSource(const std::string& file) {
  std::string reason;
  std::optional<std::string> read = detail::readInputText(file, "the source", reason);
  if (!read) return std::nullopt;
  std::string result = std::move(*read);
  // The loader skips a UTF-8 byte order mark, so its columns count from after it.
  if (result.compare(0, 3, "\xEF\xBB\xBF") == 0) result.erase(0, 3);
  return result;
}

}  // namespace

std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics,
                              std::optional<SourceText> inMemory) {
  // Longer source lines (a scene written as one line of JSON) are shown as a window around the
  // column, so that each error stays a few lines long.
  constexpr std::size_t kMaxShown = 120;
  std::map<std::string, std::optional<std::string>> read;  // each other file read once
  auto textOf = [&](const std::string& file) -> std::optional<std::string_view> {
    if (inMemory && inMemory->file == file) return inMemory->text;
    auto it = read.find(file);
    if (it == read.end()) it = read.emplace(file, readSource(file)).first;
    if (!it->second) return std::nullopt;
    return std::string_view(*it->second);
  };
  std::ostringstream out;
  for (const Diagnostic& d : diagnostics) {
    const std::string& fileName = d.where.file;
    out << fileName;
    if (d.where.line > 0) out << ':' << d.where.line << ':' << d.where.column;
    out << ": error: " << printable(d.message, false) << '\n';
    const std::optional<std::string_view> text =
        d.where.line > 0 ? textOf(fileName) : std::nullopt;
    if (text) {
      const std::string_view source = sourceLine(*text, d.where.line);
      const std::size_t column =
          std::min(static_cast<std::size_t>(std::max(d.where.column, 1) - 1), source.size());
      std::size_t begin = 0, end = source.size();
      if (source.size() > kMaxShown) {
        begin = column > kMaxShown / 2 ? column - kMaxShown / 2 : 0;
        end = std::min(source.size(), begin + kMaxShown);
        begin = end - std::min(end, kMaxShown);
        while (begin > 0 && isUtf8Continuation(source[begin])) --begin;
        while (end < source.size() && isUtf8Continuation(source[end])) ++end;
      }
      const std::string before = begin > 0 ? "..." : "";
      const std::string after = end < source.size() ? "..." : "";
      const std::string number = std::to_string(d.where.line);
      out << ' ' << number << " | " << before << printable(source.substr(begin, end - begin), true)
          << after << '\n';
      out << ' ' << std::string(number.size(), ' ') << " | " << std::string(before.size(), ' ');
      // One space per character the terminal shows: tabs kept so the caret lines up, a UTF-8
      // character counted once, a control character as the four of its \xNN.
      for (std::size_t c = begin; c < column; ++c) {
        const char ch = source[c];
        const auto u = static_cast<unsigned char>(ch);
        if (isUtf8Continuation(ch)) continue;
        if (ch == '\t')
          out << '\t';
        else if (u < 0x20 || u == 0x7F)
          out << "    ";
        else
          out << ' ';
      }
      out << "^\n";
    }
    for (const std::string& note : d.notes)
      out << fileName << ": note: " << printable(note, false) << '\n';
  }
  return out.str();
}

std::string closestMatch(std::string_view word, std::span<const std::string_view> candidates) {
  // A typo changes a few letters; beyond a third of the word it is another word.
  const std::size_t limit = std::max<std::size_t>(1, (word.size() + 2) / 3);
  // Only a candidate nearer than the best so far can replace it (the first of equals wins), so
  // each distance is computed only up to that bound. The work of one suggestion is capped: a
  // comparison that could take more cells than remain in kSuggestionCells is not started.
  std::string_view best;
  std::size_t bestDistance = limit + 1;
  std::size_t cells = 0;
  for (const std::string_view c : candidates) {
    const std::size_t bound = bestDistance - 1;
    const std::size_t lengthGap =
        word.size() > c.size() ? word.size() - c.size() : c.size() - word.size();
    if (lengthGap > bound) continue;
    const std::size_t mostCells = (word.size() + 1) * (2 * bound + 1);
    if (cells + mostCells > kSuggestionCells) break;
    const std::size_t d = editDistanceAtMost(word, c, bound, cells);
    if (d <= bound) {
      bestDistance = d;
      best = c;
      if (d == 0) break;
    }
  }
  return std::string(best);
}

std::string didYouMean(std::string_view word, std::span<const std::string_view> candidates) {
  const std::string match = closestMatch(word, candidates);
  return match.empty() ? std::string{} : " (did you mean '" + match + "'?)";
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::vector<std::string_view> views(candidates.begin(), candidates.end());
  return didYouMean(word, views);
}

std::string nameList(std::span<const std::string_view> names, std::string_view beforeLast) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += i + 1 == names.size() ? beforeLast : ", ";
    list += names[i];
  }
  return list;
}

}  // namespace articula::scene
