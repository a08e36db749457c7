#pragma once
// The links of a figure as a tree, checked without knowing the file format: names unique, every
// parent declared, no link its own parent, the first link the root, no cycles. A YAML reader and
// a URDF reader declare their links with their own source locations and get the same located
// diagnostics and the same parent-before-child order.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/diagnostics.hpp"

namespace articula::scene {

// One link as declared, in declaration order.
struct LinkDeclaration {
  std::string name;
  SourceLocation nameWhere;
  // The parent's name as given; nullopt: the link declared just before (the first link: none).
  std::optional<std::string> parent{};
  SourceLocation parentWhere{};  // where the parent is named, when it is
};

struct LinkTree {
  std::vector<int> parent;       // per declaration: the parent's declaration index, -1 for the root
  std::vector<int> order;        // figure index -> declaration index, parents before children
  std::vector<int> figureIndex;  // declaration index -> figure index
};

class LinkTreeBuilder {
 public:
  // Declares the next link. A name declared before is reported at once ("duplicate link name",
  // with a note on the line of the first), so that it comes in order with the reader's errors.
  void add(LinkDeclaration link, std::vector<Diagnostic>& diagnostics);

  // Resolves the parents and orders the links depth first, children in declaration order (so a
  // link's subtree comes before its next sibling, and a chain or a tree declared top-down keeps
  // its declaration order). Reports an unknown parent (with a likely typo's correction), a link
  // that is its own parent, a parent on the first link and the first cycle found; nullopt after
  // any of them, or when add() reported anything.
  std::optional<LinkTree> build(std::vector<Diagnostic>& diagnostics) const;

 private:
  std::vector<LinkDeclaration> links_;
  std::map<std::string, std::size_t> byName_;  // the first link of each name
  bool failed_ = false;
};

}  // namespace articula::scene
