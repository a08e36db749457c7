#include "scene/link_tree.hpp"

#include <algorithm>
#include <map>

namespace articula::scene {
void LinkTreeBuilder::add(LinkDeclaration link, std::vector<Diagnostic>& diagnostics) {
  const auto [first, inserted] = byName_.emplace(link.name, links_.size());
  if (!inserted) {
    diagnostics.push_back({link.nameWhere,
                           "duplicate link name " + quote(link.name),
                           {"the first link named " + quote(link.name) + " is at line " +
                            std::to_string(links_[first->second].nameWhere.line)}});
    failed_ = true;
  }
  links_.push_back(std::move(link));
}

std::optional<LinkTree> LinkTreeBuilder::build(std::vector<Diagnostic>& diagnostics) const {
  if (failed_ || links_.empty()) return std::nullopt;
  std::vector<std::string> names;
  for (const LinkDeclaration& l : links_) names.push_back(l.name);

  // The first link is the root; an omitted parent is the link declared before.
  LinkTree tree;
  tree.parent.assign(links_.size(), -1);
  bool ok = true;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const LinkDeclaration& l = links_[i];
    if (l.parent) {
      const auto it = byName_.find(*l.parent);
      if (it == byName_.end()) {
        diagnostics.push_back({l.parentWhere,
                               "unknown parent link " + quote(*l.parent) + " of link " +
                                   quote(l.name) + didYouMean(*l.parent, names),
                               {}});
        ok = false;
      } else if (it->second == i) {
        diagnostics.push_back(
            {l.parentWhere, "link " + quote(l.name) + " cannot be its own parent", {}});
        ok = false;
      } else {
        tree.parent[i] = static_cast<int>(it->second);
      }
    } else if (i > 0) {
      tree.parent[i] = static_cast<int>(i) - 1;
    }
  }
  if (!ok) return std::nullopt;
  if (tree.parent[0] >= 0) {
    diagnostics.push_back({links_[0].parentWhere,
                           "the first link " + quote(links_[0].name) +
                               " is the root and has no parent; place it in the world with "
                               "'figure.root'",
                           {}});
    return std::nullopt;
  }

  // Cycles: walk up from every link not yet known to reach the root, marking the path; meeting
  // the path itself again is a cycle. Linear in the number of links.
  enum : char { kUnseen, kOnPath, kReachesRoot };
  std::vector<char> state(links_.size(), kUnseen);
  std::vector<int> path;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    path.clear();
    int at = static_cast<int>(i);
    while (at >= 0 && state[static_cast<std::size_t>(at)] == kUnseen) {
      state[static_cast<std::size_t>(at)] = kOnPath;
      path.push_back(at);
      at = tree.parent[static_cast<std::size_t>(at)];
    }
    if (at >= 0 && state[static_cast<std::size_t>(at)] == kOnPath) {
      // The cycle is the path from `at` on. Report it at its first member in declaration order
      // that names a parent (a cycle needs one: an omitted parent points to an earlier link).
      const auto first = std::find(path.begin(), path.end(), at);
      std::vector<int> cycle(first, path.end());
      int reported = -1;
      for (const int c : cycle)
        if (links_[static_cast<std::size_t>(c)].parent && (reported < 0 || c < reported))
          reported = c;
      const auto start = std::find(cycle.begin(), cycle.end(), reported);
      std::rotate(cycle.begin(), start, cycle.end());
      const LinkDeclaration& r = links_[static_cast<std::size_t>(reported)];
      std::string chain;
      for (const int c : cycle) chain += links_[static_cast<std::size_t>(c)].name + " -> ";
      chain += r.name;
      diagnostics.push_back(
          {r.parentWhere,
           "link " + quote(r.name) + " is part of a cycle of parents: a figure must be a tree",
           {"the cycle, each link followed by its parent: " + chain}});
      return std::nullopt;
    }
    for (const int p : path) state[static_cast<std::size_t>(p)] = kReachesRoot;
  }

  // Depth first from the root, children pushed in reverse so that they come out in declaration
  // order.
  tree.figureIndex.assign(links_.size(), -1);
  std::vector<std::vector<int>> children(links_.size());
  for (std::size_t i = 1; i < links_.size(); ++i)
    children[static_cast<std::size_t>(tree.parent[i])].push_back(static_cast<int>(i));
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int at = stack.back();
    stack.pop_back();
    tree.figureIndex[static_cast<std::size_t>(at)] = static_cast<int>(tree.order.size());
    tree.order.push_back(at);
    const auto& c = children[static_cast<std::size_t>(at)];
    for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
  }
  return tree;
}

}  // namespace articula::scene
