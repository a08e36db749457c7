#include "io/assimp_guard.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.hpp"

namespace articula::io {
namespace {

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& reason) {
  fileError(file, reason + " (checked before assimp, which hangs or crashes on such files)");
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// 'text' (built by appending: g++ 12 warns falsely (-Wrestrict) on "'" + std::string).
std::string inQuotes(std::string_view text) {
  std::string q;
  q.reserve(text.size() + 2);
  q += '\'';
  q += text;
  q += '\'';
  return q;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<std::uint64_t> parseCount(std::string_view s) {
  if (s.empty() || s.size() > 19) return std::nullopt;
  std::uint64_t value = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return value;
}

// ---- PLY
// -----------------------------------------------------------------------------------------

struct PlyType {
  int bytes = 0;
  bool isSigned = false;
  bool isFloat = false;
};

std::optional<PlyType> plyType(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType{1, true, false};
  if (name == "uchar" || name == "uint8") return PlyType{1, false, false};
  if (name == "short" || name == "int16") return PlyType{2, true, false};
  if (name == "ushort" || name == "uint16") return PlyType{2, false, false};
  if (name == "int" || name == "int32") return PlyType{4, true, false};
  if (name == "uint" || name == "uint32") return PlyType{4, false, false};
  if (name == "float" || name == "float32") return PlyType{4, true, true};
  if (name == "double" || name == "float64") return PlyType{8, true, true};
  return std::nullopt;
}

std::uint64_t maxOf(const PlyType& t) {
  const int bits = 8 * t.bytes - (t.isSigned ? 1 : 0);
  return bits >= 64 ? std::numeric_limits<std::uint64_t>::max() : (std::uint64_t{1} << bits) - 1;
}

struct PlyProperty {
  bool list = false;
  PlyType count;  // lists only
  PlyType value;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLittle, BinaryBig };

void checkPly(const std::filesystem::path& file, std::string_view text) {
  // Header: lines up to the one that is exactly "end_header".
  std::size_t pos = 0;
  std::size_t lineNo = 0;
  std::optional<PlyFormat> format;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    const std::size_t end = eol == std::string::npos ? text.size() : eol;
    const std::string_view line(text.data() + pos, end - pos);
    pos = eol == std::string::npos ? text.size() : eol + 1;
    ++lineNo;
    const auto w = words(line);
    const auto bad = [&](const std::string& what) {
      refuse(file, "PLY header line " + std::to_string(lineNo) + ": " + what);
    };
    if (lineNo == 1) {
      if (w.size() != 1 || lower(std::string(w[0])) != "ply") bad("the first line is not 'ply'");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (w.size() != 1) bad("'end_header' is followed by more text");
      ended = true;
      break;
    }
    if (w[0] == "format") {
      if (w.size() != 3) bad("'format' needs a format and a version");
      if (w[1] == "ascii")
        format = PlyFormat::Ascii;
      else if (w[1] == "binary_little_endian")
        format = PlyFormat::BinaryLittle;
      else if (w[1] == "binary_big_endian")
        format = PlyFormat::BinaryBig;
      else
        bad("unknown format " + inQuotes(w[1]));
    } else if (w[0] == "element") {
      if (w.size() != 3) bad("'element' needs a name and a count");
      const auto count = parseCount(w[2]);
      if (!count) bad("element count " + inQuotes(w[2]) + " is not a number");
      elements.push_back({std::string(w[1]), *count, {}});
    } else if (w[0] == "property") {
      if (elements.empty()) bad("a property before any element");
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        const auto c = plyType(w[2]);
        const auto v = plyType(w[3]);
        if (!c || !v || c->isFloat) bad("bad list property types");
        p.list = true;
        p.count = *c;
        p.value = *v;
      } else if (w.size() == 3) {
        const auto v = plyType(w[1]);
        if (!v) bad("unknown property type " + inQuotes(w[1]));
        p.value = *v;
      } else {
        bad("malformed property");
      }
      elements.back().properties.push_back(p);
    }
    // Any other line is a comment: assimp's header parser skips what it does not know (old
    // exporters, Blender 2.47 among them, wrote free text there), and the checks above and below
    // see every line that decides how the body is read.
  }
  if (!ended) refuse(file, "PLY header has no 'end_header' line");
  if (!format) refuse(file, "PLY header has no 'format' line");

  // Body: walk every element instance; every list length must fit its type and the data.
  if (*format == PlyFormat::Ascii) {
    // One element instance per line (as the format says and assimp reads it), printable text only.
    std::size_t i = pos;
    std::size_t line = lineNo;
    const auto nextLine = [&]() -> std::optional<std::vector<std::string_view>> {
      while (i < text.size()) {
        const std::size_t eol = std::min(text.find('\n', i), text.size());
        const std::string_view l(text.data() + i, eol - i);
        i = eol + (eol < text.size() ? 1 : 0);
        ++line;
        for (char c : l) {
          const auto u = static_cast<unsigned char>(c);
          if ((u < 0x20 && c != '\t' && c != '\r') || u >= 0x7f)
            refuse(file, "PLY line " + std::to_string(line) + " holds a control or non-ASCII byte");
        }
        auto w = words(l);
        if (!w.empty()) return w;
      }
      return std::nullopt;
    };
    for (const PlyElement& e : elements)
      for (std::uint64_t k = 0; k < e.count && !e.properties.empty(); ++k) {
        const auto w = nextLine();
        const std::string where = "element " + inQuotes(e.name) + " " + std::to_string(k) +
                                  " (line " + std::to_string(line) + ")";
        if (!w) refuse(file, "PLY data ends before " + where);
        std::size_t used = 0;
        for (const PlyProperty& p : e.properties) {
          if (used >= w->size()) refuse(file, "PLY " + where + " has too few values");
          const std::string_view token = (*w)[used++];
          if (!p.list) continue;
          const auto n = parseCount(token);
          if (!n || *n > maxOf(p.count))
            refuse(file,
                   "PLY list length " + inQuotes(token) + " in " + where + " is not a valid count");
          if (*n > w->size() - used) refuse(file, "PLY " + where + " has too few values");
          used += static_cast<std::size_t>(*n);
        }
        if (used != w->size()) refuse(file, "PLY " + where + " has too many values");
      }
    return;
  }
  const bool little = *format == PlyFormat::BinaryLittle;
  std::size_t at = pos;
  const auto readUnsigned = [&](const PlyType& t) -> std::uint64_t {
    std::uint64_t v = 0;
    for (int b = 0; b < t.bytes; ++b) {
      const auto byte = static_cast<unsigned char>(
          text[at + static_cast<std::size_t>(little ? t.bytes - 1 - b : b)]);
      v = (v << 8) | byte;
    }
    if (t.isSigned && (v >> (8 * t.bytes - 1)) != 0)
      return std::numeric_limits<std::uint64_t>::max();  // negative
    return v;
  };
  for (const PlyElement& e : elements)
    for (std::uint64_t k = 0; k < e.count && !e.properties.empty(); ++k)
      for (const PlyProperty& p : e.properties) {
        const auto ends = [&]() {
          refuse(file,
                 "PLY data ends inside element " + inQuotes(e.name) + " " + std::to_string(k));
        };
        if (!p.list) {
          if (text.size() - at < static_cast<std::size_t>(p.value.bytes)) ends();
          at += static_cast<std::size_t>(p.value.bytes);
          continue;
        }
        if (text.size() - at < static_cast<std::size_t>(p.count.bytes)) ends();
        const std::uint64_t n = readUnsigned(p.count);
        at += static_cast<std::size_t>(p.count.bytes);
        if (n == std::numeric_limits<std::uint64_t>::max())
          refuse(file, "PLY list length in element " + inQuotes(e.name) + " " + std::to_string(k) +
                           " is negative");
        const std::uint64_t size = n * static_cast<std::uint64_t>(p.value.bytes);
        if (text.size() - at < size) ends();
        at += static_cast<std::size_t>(size);
      }
}

std::size_t lineAt(std::string_view text, std::size_t at) {
  return 1 + static_cast<std::size_t>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// ---- Graphs -------------------------------------------------------------------------------------

// True if the directed graph (edges[from] = {to...}) has a cycle. Iterative: inputs may be deep.
bool hasCycle(const std::vector<std::vector<std::size_t>>& edges) {
  enum Mark : unsigned char { kNew, kOpen, kDone };
  std::vector<Mark> mark(edges.size(), kNew);
  std::vector<std::pair<std::size_t, std::size_t>> stack;  // (vertex, next edge)
  for (std::size_t root = 0; root < edges.size(); ++root) {
    if (mark[root] != kNew) continue;
    stack.push_back({root, 0});
    mark[root] = kOpen;
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      if (next == edges[v].size()) {
        mark[v] = kDone;
        stack.pop_back();
        continue;
      }
      const std::size_t w = edges[v][next++];
      if (mark[w] == kOpen) return true;
      if (mark[w] == kNew) {
        mark[w] = kOpen;
        stack.push_back({w, 0});
      }
    }
  }
  return false;
}

// How deep and how large the tree of a node graph (edges[parent] = {children...}, no cycle) is
// once each node is instanced under each of its parents, as assimp builds it: its longest chain of
// nodes, and its number of nodes from the roots (nodes without a parent). Both saturate past the
// limits. Iterative: inputs may be deep.
struct TreeSize {
  std::uint64_t depth = 0, nodes = 0;
};
TreeSize expandedTree(const std::vector<std::vector<std::size_t>>& edges) {
  constexpr std::uint64_t kCap = kMaxMeshNodes + 1;
  const std::size_t n = edges.size();
  std::vector<std::uint64_t> depth(n, 0), size(n, 0);
  std::vector<bool> done(n, false), hasParent(n, false);
  for (const auto& children : edges)
    for (const std::size_t c : children) hasParent[c] = true;
  std::vector<std::pair<std::size_t, std::size_t>> stack;  // (node, next child)
  TreeSize tree;
  for (std::size_t root = 0; root < n; ++root) {
    if (done[root]) continue;
    stack.push_back({root, 0});
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      if (next < edges[v].size()) {
        const std::size_t w = edges[v][next++];
        if (!done[w]) stack.push_back({w, 0});
        continue;
      }
      std::uint64_t d = 0, s = 1;
      for (const std::size_t c : edges[v]) {
        d = std::max(d, depth[c]);
        s = std::min(kCap, s + size[c]);
      }
      depth[v] = std::min(kCap, d + 1);
      size[v] = s;
      done[v] = true;
      tree.depth = std::max(tree.depth, depth[v]);
      stack.pop_back();
    }
    if (!hasParent[root]) tree.nodes = std::min(kCap, tree.nodes + size[root]);
  }
  return tree;
}

// Refuses a node graph (no cycle) whose tree, as assimp builds it recursively, is too deep or
// too large. what: "glTF nodes".
void refuseHugeTree(const std::filesystem::path& file, const std::vector<std::vector<std::size_t>>& edges,
                    const std::string& what) {
  const TreeSize tree = expandedTree(edges);
  if (tree.depth > kMaxMeshNodeDepth)
    refuse(file, what + " nest deeper than " + std::to_string(kMaxMeshNodeDepth) + " levels");
  if (tree.nodes > kMaxMeshNodes)
    refuse(file, what + " make more than " + std::to_string(kMaxMeshNodes) +
                     " nodes once each is placed under each of its parents");
}

// ---- Nesting of JSON, XML and ascii FBX ------------------------------------------------------------

// JSON (a .gltf file, or a .glb's JSON chunk at `offset` in the file) nested deeper than
// kMaxMeshNesting: assimp's parser recurses once per level.
void checkJsonNesting(const std::filesystem::path& file, std::string_view text, std::size_t offset) {
  std::size_t depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxMeshNesting)
        refuse(file, "JSON nesting deeper than " + std::to_string(kMaxMeshNesting) + " levels, at byte " +
                         std::to_string(offset + i));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

// XML elements nested deeper than kMaxMeshNesting: assimp's XML readers (Collada, and those it
// would guess from the content) recurse once per level.
void checkXmlNesting(const std::filesystem::path& file, std::string_view text) {
  std::size_t depth = 0;
  for (std::size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
    const std::string_view rest = text.substr(at);
    std::string_view skipTo;
    if (rest.starts_with("<!--"))
      skipTo = "-->";
    else if (rest.starts_with("<![CDATA["))
      skipTo = "]]>";
    else if (rest.starts_with("<?"))
      skipTo = "?>";
    if (!skipTo.empty()) {
      at = text.find(skipTo, at);
      if (at == std::string_view::npos) return;  // malformed XML: assimp says so
      continue;
    }
    // The tag's end: the first '>' outside quotes.
    std::size_t close = at + 1;
    for (char quote = 0; close < text.size(); ++close) {
      const char c = text[close];
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      }
    }
    if (close >= text.size()) return;
    if (rest.starts_with("</")) {
      if (depth > 0) --depth;
    } else if (!rest.starts_with("<!") && text[close - 1] != '/' && ++depth > kMaxMeshNesting) {
      refuse(file, "line " + std::to_string(lineAt(text, at)) + ": XML nesting deeper than " +
                       std::to_string(kMaxMeshNesting) + " levels");
    }
    at = close;
  }
}

// Ascii FBX scopes ({ ... }) nested deeper than kMaxMeshNesting: assimp's parser recurses per scope.
void checkFbxAsciiNesting(const std::filesystem::path& file, std::string_view text) {
  std::size_t depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';') {  // a comment, to the end of the line
      i = std::min(text.find('\n', i), text.size());
    } else if (c == '"') {
      i = std::min(text.find('"', i + 1), text.size());
    } else if (c == '{') {
      if (++depth > kMaxMeshNesting)
        refuse(file, "line " + std::to_string(lineAt(text, i)) + ": FBX scopes nested deeper than " +
                         std::to_string(kMaxMeshNesting) + " levels");
    } else if (c == '}' && depth > 0) {
      --depth;
    }
  }
}

// ---- glTF nodes ---------------------------------------------------------------------------------

// The node tree of a glTF file's JSON: assimp builds it recursively from the children lists.
void checkGltfNodes(const std::filesystem::path& file, std::string_view text) {
  const nlohmann::json doc = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return;  // assimp says what is wrong
  const auto nodes = doc.find("nodes");
  if (nodes == doc.end() || !(nodes->is_array() || nodes->is_object())) return;
  if (nodes->size() > kMaxMeshNodes)
    refuse(file, "glTF file has " + std::to_string(nodes->size()) + " nodes, more than " +
                     std::to_string(kMaxMeshNodes));
  // glTF 2.0: an array, children by index; glTF 1.0: an object, children by name.
  std::unordered_map<std::string, std::size_t> byName;
  std::size_t k = 0;
  if (nodes->is_object())
    for (auto it = nodes->begin(); it != nodes->end(); ++it) byName.emplace(it.key(), k++);
  std::vector<std::vector<std::size_t>> edges(nodes->size());
  k = 0;
  for (auto it = nodes->begin(); it != nodes->end(); ++it, ++k) {
    if (!it->is_object()) continue;
    const auto children = it->find("children");
    if (children == it->end() || !children->is_array()) continue;
    for (const nlohmann::json& child : *children) {
      if (child.is_number_unsigned() && child.get<std::uint64_t>() < edges.size())
        edges[k].push_back(static_cast<std::size_t>(child.get<std::uint64_t>()));
      else if (child.is_string())
        if (const auto found = byName.find(child.get<std::string>()); found != byName.end())
          edges[k].push_back(found->second);
    }
  }
  if (hasCycle(edges)) refuse(file, "glTF nodes are their own ancestors (a cycle of children)");
  refuseHugeTree(file, edges, "glTF nodes");
}

// ---- Collada
// ---------------------------------------------------------------------------------------

std::string_view attribute(std::string_view tag, std::string_view name) {
  for (std::size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1)) {
    if (at == 0 || !isSpace(tag[at - 1])) continue;
    std::size_t i = at + name.size();
    while (i < tag.size() && isSpace(tag[i])) ++i;
    if (i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && isSpace(tag[i])) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const std::size_t close = tag.find(tag[i], i + 1);
    if (close == std::string_view::npos) return {};
    return tag.substr(i + 1, close - i - 1);
  }
  return {};
}

// A count attribute of a Collada element: absent gives `absent`; a whole number in plain decimal
// (as the schema's unsigned types are written: an optional '+', digits) gives its value, beyond
// 2^64 the largest value; anything else (assimp's pugixml would read "0x18", "24x" or "-1" as
// numbers of its own) gives nothing, and the file is refused.
std::optional<std::uint64_t> countAttribute(std::string_view tag, std::string_view name,
                                            std::uint64_t absent) {
  std::string_view value = attribute(tag, name);
  while (!value.empty() && isSpace(value.front())) value.remove_prefix(1);
  while (!value.empty() && isSpace(value.back())) value.remove_suffix(1);
  if (value.empty()) return absent;
  if (value.front() == '+') value.remove_prefix(1);
  if (value.empty() || value.find_first_not_of("0123456789") != std::string_view::npos)
    return std::nullopt;
  while (value.size() > 1 && value.front() == '0') value.remove_prefix(1);
  if (value.size() > 19) return std::numeric_limits<std::uint64_t>::max();
  return parseCount(value);
}

void checkCollada(const std::filesystem::path& file, std::string_view text) {
  // Index lists: only digits and white space.
  for (const std::string_view tag : {std::string_view("<p>"), std::string_view("<h>")}) {
    const std::string close = "</" + std::string(tag.substr(1));
    for (std::size_t at = text.find(tag); at != std::string_view::npos;
         at = text.find(tag, at + 1)) {
      const std::size_t begin = at + tag.size();
      const std::size_t end = text.find(close, begin);
      const std::size_t stop = end == std::string_view::npos ? text.size() : end;
      const std::size_t bad = std::min(text.find_first_not_of("0123456789 \t\r\n", begin), stop);
      if (bad < stop || end == std::string_view::npos)
        refuse(file, "line " + std::to_string(lineAt(text, bad)) + ": Collada index list " +
                         std::string(tag) + " holds something other than digits");
    }
  }
  // Node graph: containment and <instance_node url="#id"> must not form a cycle (assimp recurses
  // without end and overflows the stack).
  std::vector<std::vector<std::size_t>> edges;
  std::unordered_map<std::string_view, std::vector<std::size_t>> nodesById;
  std::vector<std::pair<std::size_t, std::string_view>> instances;
  std::vector<std::size_t> open;
  // The data arrays assimp reads (float, Name and IDREF) and the accessors of <technique_common>
  // that read them: assimp indexes an array through its accessor without checking that the
  // accessor fits, and takes an array without a count as empty, so reading it dereferences a
  // null pointer.
  struct Accessor {
    std::size_t at;
    std::string_view source;
    std::uint64_t count, stride, offset;
    std::uint64_t params = 0;
  };
  std::unordered_map<std::string_view, std::uint64_t> arrayCounts;  // id -> the smallest count
  std::vector<Accessor> accessors;
  constexpr std::size_t kNoAccessor = std::numeric_limits<std::size_t>::max();
  std::size_t openAccessor = kNoAccessor;  // the accessor whose <param>s are being counted
  int techniqueCommon = 0;
  const auto count = [&](std::string_view tag, std::size_t at, std::string_view element,
                         std::string_view name, std::uint64_t absent) {
    const std::optional<std::uint64_t> value = countAttribute(tag, name, absent);
    if (!value)
      refuse(file, "line " + std::to_string(lineAt(text, at)) + ": Collada <" +
                       std::string(element) + "> " + std::string(name) + "='" +
                       std::string(attribute(tag, name)) + "' is not a whole number");
    return *value;
  };
  for (std::size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
    const std::string_view rest = text.substr(at);
    std::string_view skipTo;
    if (rest.substr(0, 4) == "<!--")
      skipTo = "-->";
    else if (rest.substr(0, 9) == "<![CDATA[")
      skipTo = "]]>";
    if (!skipTo.empty()) {
      const std::size_t end = text.find(skipTo, at);
      if (end == std::string_view::npos) return;  // malformed XML: assimp says so
      at = end;
      continue;
    }
    const std::size_t close = text.find('>', at);
    if (close == std::string_view::npos) return;
    const std::string_view tag = text.substr(at, close - at + 1);
    const bool selfClosing = tag.size() >= 2 && tag[tag.size() - 2] == '/';
    const auto named = [&](std::string_view name) {
      return tag.size() > name.size() + 1 && tag.substr(1, name.size()) == name &&
             (isSpace(tag[name.size() + 1]) || tag[name.size() + 1] == '>' ||
              tag[name.size() + 1] == '/');
    };
    if (named("node")) {
      const std::size_t v = edges.size();
      edges.emplace_back();
      nodesById[attribute(tag, "id")].push_back(v);
      if (!open.empty()) edges[open.back()].push_back(v);
      if (!selfClosing) open.push_back(v);
    } else if (named("/node")) {
      if (!open.empty()) open.pop_back();
    } else if (named("instance_node") && !open.empty()) {
      const std::string_view url = attribute(tag, "url");
      if (url.size() > 1 && url[0] == '#') instances.emplace_back(open.back(), url.substr(1));
    } else if (named("float_array") || named("Name_array") || named("IDREF_array")) {
      const std::string_view element = tag.substr(1, tag.find_first_of(" \t\r\n/>") - 1);
      const std::uint64_t n = count(tag, at, element, "count", 0);
      const auto [it, added] = arrayCounts.try_emplace(attribute(tag, "id"), n);
      if (!added) it->second = std::min(it->second, n);
    } else if (named("technique_common")) {
      if (!selfClosing) ++techniqueCommon;
    } else if (named("/technique_common")) {
      if (techniqueCommon > 0) --techniqueCommon;
    } else if (named("accessor") && techniqueCommon > 0) {
      const std::string_view source = attribute(tag, "source");
      if (source.size() > 1 && source[0] == '#') {
        accessors.push_back({at, source.substr(1), count(tag, at, "accessor", "count", 0),
                             count(tag, at, "accessor", "stride", 1),
                             count(tag, at, "accessor", "offset", 0)});
        if (!selfClosing) openAccessor = accessors.size() - 1;
      }
    } else if (named("/accessor")) {
      openAccessor = kNoAccessor;
    } else if (named("param") && openAccessor != kNoAccessor) {
      ++accessors[openAccessor].params;
    }
    at = close;
  }
  constexpr std::uint64_t kHuge = std::numeric_limits<std::uint64_t>::max();
  const auto add = [](std::uint64_t a, std::uint64_t b) { return a > kHuge - b ? kHuge : a + b; };
  const auto times = [](std::uint64_t a, std::uint64_t b) {
    return a != 0 && b > kHuge / a ? kHuge : a * b;
  };
  for (const Accessor& a : accessors) {
    if (a.count == 0) continue;  // reads nothing
    const auto found = arrayCounts.find(a.source);
    if (found == arrayCounts.end()) continue;  // not a data array assimp reads this way
    // Counting lines is linear in the file: only for the message.
    const auto where = [&] {
      return "line " + std::to_string(lineAt(text, a.at)) + ": Collada <accessor> of '" +
             std::string(a.source) + "'";
    };
    if (a.stride == 0) refuse(file, where() + " has stride 0");
    // The last element starts at offset + (count - 1) * stride and reads one value per <param>
    // (assimp reads a param's value at its position in the element).
    const std::uint64_t reads =
        add(add(a.offset, times(a.count - 1, a.stride)), std::max<std::uint64_t>(a.params, 1));
    if (reads > found->second)
      refuse(file, where() + " reads " +
                       (reads == kHuge ? std::string("more than 2^64") : std::to_string(reads)) +
                       " values, but the array holds " + std::to_string(found->second) +
                       " (its count attribute)");
  }
  for (const auto& [from, id] : instances)
    if (const auto it = nodesById.find(id); it != nodesById.end())
      for (const std::size_t v : it->second) edges[from].push_back(v);
  if (hasCycle(edges))
    refuse(file, "Collada nodes instance themselves (a cycle of <instance_node>)");
  refuseHugeTree(file, edges, "Collada nodes (with their <instance_node>s)");
}

// A glTF file's JSON (at `offset` in the file): its nesting, then its node tree.
void checkGltfJson(const std::filesystem::path& file, std::string_view json, std::size_t offset) {
  checkJsonNesting(file, json, offset);
  checkGltfNodes(file, json);
}

// ---- glTF binary
// -----------------------------------------------------------------------------------

std::uint64_t readLe(std::string_view t, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int b = bytes - 1; b >= 0; --b)
    v = (v << 8) | static_cast<unsigned char>(t[at + static_cast<std::size_t>(b)]);
  return v;
}

void checkGlb(const std::filesystem::path& file, std::string_view t) {
  // assimp 5.2.5 allocates and reads whatever a chunk header claims (4 GB takes minutes).
  if (t.size() < 20) refuse(file, "binary glTF is shorter than its header");
  const std::uint64_t version = readLe(t, 4, 4);
  const std::uint64_t length = readLe(t, 8, 4);
  if (length > t.size())
    refuse(file, "binary glTF header says " + std::to_string(length) + " bytes, the file has " +
                     std::to_string(t.size()));
  if (version == 1) {
    if (20 + readLe(t, 12, 4) > length)
      refuse(file, "binary glTF 1.0 content length exceeds the file");
    checkGltfJson(file, t.substr(20, static_cast<std::size_t>(readLe(t, 12, 4))), 20);
    return;
  }
  if (version != 2)
    refuse(file, "binary glTF version " + std::to_string(version) + " is neither 1 nor 2");
  for (std::uint64_t at = 12; at < length;) {
    if (length - at < 8) refuse(file, "binary glTF chunk header is cut short");
    const std::uint64_t chunk = readLe(t, static_cast<std::size_t>(at), 4);
    if (chunk > length - at - 8)
      refuse(file, "binary glTF chunk of " + std::to_string(chunk) + " bytes exceeds the file");
    if (at == 12 && t.substr(16, 4) == "JSON")
      checkGltfJson(file, t.substr(20, static_cast<std::size_t>(chunk)), 20);
    at += 8 + chunk;
  }
}

// ---- FBX
// -----------------------------------------------------------------------------------------

struct Connection {
  std::int64_t child;
  std::int64_t parent;
};

void refuseConnectionCycle(const std::filesystem::path& file,
                           const std::vector<Connection>& connections) {
  std::vector<std::int64_t> ids;
  for (const Connection& c : connections) {
    ids.push_back(c.child);
    ids.push_back(c.parent);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  const auto index = [&](std::int64_t id) {
    return static_cast<std::size_t>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin());
  };
  std::vector<std::vector<std::size_t>> edges(ids.size());
  for (const Connection& c : connections) edges[index(c.child)].push_back(index(c.parent));
  // assimp follows object-object connections recursively and overflows the stack on a cycle.
  if (hasCycle(edges)) refuse(file, "FBX object connections form a cycle");
  std::vector<std::vector<std::size_t>> children(ids.size());
  for (const Connection& c : connections) children[index(c.parent)].push_back(index(c.child));
  refuseHugeTree(file, children, "FBX objects (by their connections)");
}

std::optional<std::int64_t> parseInt(std::string_view s) {
  bool negative = false;
  if (!s.empty() && s[0] == '-') {
    negative = true;
    s.remove_prefix(1);
  }
  const auto v = parseCount(s);
  if (!v || *v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    return std::nullopt;
  return negative ? -static_cast<std::int64_t>(*v) : static_cast<std::int64_t>(*v);
}

void checkFbxAscii(const std::filesystem::path& file, std::string_view t) {
  // Lines like:  C: "OO",1002,0
  std::vector<Connection> connections;
  for (std::size_t at = t.find("C:"); at != std::string_view::npos; at = t.find("C:", at + 2)) {
    if (at > 0 && !isSpace(t[at - 1])) continue;
    const std::size_t eol = std::min(t.find('\n', at), t.size());
    std::string_view line = t.substr(at + 2, eol - at - 2);
    std::vector<std::string_view> fields;
    for (std::size_t i = 0; i <= line.size();) {
      const std::size_t comma = std::min(line.find(',', i), line.size());
      std::string_view f = line.substr(i, comma - i);
      while (!f.empty() && isSpace(f.front())) f.remove_prefix(1);
      while (!f.empty() && isSpace(f.back())) f.remove_suffix(1);
      fields.push_back(f);
      i = comma + 1;
    }
    if (fields.size() < 3 || fields[0] != "\"OO\"") continue;
    const auto child = parseInt(fields[1]);
    const auto parent = parseInt(fields[2]);
    if (child && parent) connections.push_back({*child, *parent});
  }
  refuseConnectionCycle(file, connections);
}

void checkFbxBinary(const std::filesystem::path& file, std::string_view t) {
  // Kaydara header (23 bytes), version (4), then records: end offset, property count, property
  // bytes (32-bit before 7.5, 64-bit from 7.5), name length (1), name, properties, children.
  if (t.size() < 27) return;
  const bool wide = readLe(t, 23, 4) >= 7500;
  const std::size_t word = wide ? 8 : 4;
  const std::size_t headerSize = 3 * word + 1;
  struct Record {
    std::uint64_t end = 0;
    std::string_view name;
    std::size_t properties = 0;  // offset of the property data
    std::uint64_t propertyBytes = 0;
  };
  const auto record = [&](std::size_t at) -> std::optional<Record> {
    if (t.size() - at < headerSize) return std::nullopt;
    Record r;
    r.end = readLe(t, at, static_cast<int>(word));
    r.propertyBytes = readLe(t, at + 2 * word, static_cast<int>(word));
    const std::size_t nameLength = static_cast<unsigned char>(t[at + 3 * word]);
    if (r.end == 0) return r;  // the empty record that closes a list
    if (r.end <= at || r.end > t.size() || t.size() - at - headerSize < nameLength)
      return std::nullopt;
    r.name = t.substr(at + headerSize, nameLength);
    r.properties = at + headerSize + nameLength;
    if (r.propertyBytes > r.end - r.properties) return std::nullopt;
    return r;
  };
  // Records nest: a record's children follow its properties, up to its end, closed by an empty
  // record. assimp reads them recursively.
  std::vector<std::uint64_t> ends;  // of the records open around `at`
  for (std::size_t at = 27;;) {
    const auto r = record(at);
    if (!r) break;  // malformed: assimp reports it
    if (r->end == 0) {
      if (ends.empty()) break;
      at = static_cast<std::size_t>(ends.back());
      ends.pop_back();
      continue;
    }
    if (!ends.empty() && r->end > ends.back()) break;
    const std::uint64_t children = r->properties + r->propertyBytes;
    if (children < r->end) {
      ends.push_back(r->end);
      if (ends.size() > kMaxMeshNesting)
        refuse(file, "FBX records nested deeper than " + std::to_string(kMaxMeshNesting) + " levels, at byte " +
                         std::to_string(at));
      at = static_cast<std::size_t>(children);
    } else {
      at = static_cast<std::size_t>(r->end);
    }
  }
  std::vector<Connection> connections;
  for (std::size_t at = 27;;) {
    const auto top = record(at);
    if (!top || top->end == 0) break;  // malformed: assimp reports it
    if (top->name == "Connections") {
      for (std::size_t c = top->properties + static_cast<std::size_t>(top->propertyBytes);
           c < top->end;) {
        const auto child = record(c);
        if (!child || child->end == 0 || child->end > top->end) break;
        // Properties: 'S' "OO", then 'L' child id, 'L' parent id.
        std::size_t p = child->properties;
        const std::size_t stop = p + static_cast<std::size_t>(child->propertyBytes);
        if (stop - p >= 5 && t[p] == 'S') {
          const std::uint64_t n = readLe(t, p + 1, 4);
          if (n == 2 && stop - p >= 5 + 2 + 18 && t.substr(p + 5, 2) == "OO" && t[p + 7] == 'L' &&
              t[p + 16] == 'L')
            connections.push_back({static_cast<std::int64_t>(readLe(t, p + 8, 8)),
                                   static_cast<std::int64_t>(readLe(t, p + 17, 8))});
        }
        c = static_cast<std::size_t>(child->end);
      }
    }
    at = static_cast<std::size_t>(top->end);
  }
  refuseConnectionCycle(file, connections);
}

}  // namespace

void refuseInputsThatBreakAssimp(const std::filesystem::path& file, std::string_view t) {
  // By content, not extension: assimp falls back to guessing the format from the content.
  std::string_view start = t.substr(t.starts_with("\xef\xbb\xbf") ? 3 : 0);
  while (!start.empty() && isSpace(start.front())) start.remove_prefix(1);
  if (lower(std::string(t.substr(0, 3))) == "ply") checkPly(file, t);
  if (t.substr(0, 4) == "glTF") checkGlb(file, t);
  if (start.starts_with('{') || start.starts_with('[')) checkGltfJson(file, t, 0);
  if (start.starts_with('<')) checkXmlNesting(file, t);
  if (t.find("<COLLADA") != std::string_view::npos) checkCollada(file, t);
  // assimp takes a file for FBX if its first 200 bytes say "fbx" in any case.
  const bool fbx = lower(std::string(t.substr(0, 200))).find("fbx") != std::string::npos;
  if (t.substr(0, 18) == "Kaydara FBX Binary") {
    checkFbxBinary(file, t);
  } else {
    if (fbx) checkFbxAsciiNesting(file, t);
    if (t.find("Connections:") != std::string_view::npos) checkFbxAscii(file, t);
  }
}

}  // namespace articula::io
