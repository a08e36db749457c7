// The link tree without YAML: declarations with their own locations (as a URDF reader would give
// them) in, the parent-before-child order or located diagnostics out.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "scene/link_tree.hpp"

namespace articula::scene {
namespace {

// Link i is named on line i + 1 of robot.urdf, its parent (if any) at column 20 of that line.
LinkDeclaration link(int i, std::string name, std::optional<std::string> parent = std::nullopt) {
  LinkDeclaration d{.name = std::move(name), .nameWhere = {"robot.urdf", i + 1, 5}};
  if (parent) {
    d.parent = std::move(parent);
    d.parentWhere = {"robot.urdf", i + 1, 20};
  }
  return d;
}

struct Outcome {
  std::optional<LinkTree> tree;
  std::vector<Diagnostic> diagnostics;
};

Outcome build(const std::vector<LinkDeclaration>& links) {
  LinkTreeBuilder builder;
  Outcome outcome;
  for (const LinkDeclaration& l : links) builder.add(l, outcome.diagnostics);
  outcome.tree = builder.build(outcome.diagnostics);
  return outcome;
}

TEST(LinkTree, AChainKeepsItsDeclarationOrder) {
  const Outcome o = build({link(0, "base"), link(1, "upper"), link(2, "lower")});
  ASSERT_TRUE(o.tree) << o.diagnostics.front().message;
  EXPECT_TRUE(o.diagnostics.empty());
  EXPECT_EQ(o.tree->parent, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(o.tree->order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(o.tree->figureIndex, (std::vector<int>{0, 1, 2}));
}

TEST(LinkTree, ASubtreeComesBeforeTheNextSibling) {
  // base -> a, base -> b, a -> c, declared base, a, b, c: depth first gives base, a, c, b.
  const Outcome o =
      build({link(0, "base"), link(1, "a", "base"), link(2, "b", "base"), link(3, "c", "a")});
  ASSERT_TRUE(o.tree);
  EXPECT_EQ(o.tree->parent, (std::vector<int>{-1, 0, 0, 1}));
  EXPECT_EQ(o.tree->order, (std::vector<int>{0, 1, 3, 2}));
  EXPECT_EQ(o.tree->figureIndex, (std::vector<int>{0, 1, 3, 2}));
}

TEST(LinkTree, ADuplicateNameIsReportedWithTheFirstOnesLine) {
  const Outcome o = build({link(0, "base"), link(1, "arm"), link(2, "arm")});
  EXPECT_FALSE(o.tree);
  ASSERT_EQ(o.diagnostics.size(), 1u);
  EXPECT_EQ(o.diagnostics[0].where.file, "robot.urdf");
  EXPECT_EQ(o.diagnostics[0].where.line, 3);
  EXPECT_EQ(o.diagnostics[0].message, "duplicate link name 'arm'");
  EXPECT_EQ(o.diagnostics[0].notes,
            (std::vector<std::string>{"the first link named 'arm' is at line 2"}));
}

TEST(LinkTree, AnUnknownParentSuggestsTheLikelyTypo) {
  const Outcome o = build({link(0, "base"), link(1, "forearm"), link(2, "hand", "forarm")});
  EXPECT_FALSE(o.tree);
  ASSERT_EQ(o.diagnostics.size(), 1u);
  EXPECT_EQ(o.diagnostics[0].where.line, 3);
  EXPECT_EQ(o.diagnostics[0].where.column, 20);
  EXPECT_EQ(o.diagnostics[0].message,
            "unknown parent link 'forarm' of link 'hand' (did you mean 'forearm'?)");
}

TEST(LinkTree, ALinkCannotBeItsOwnParent) {
  const Outcome o = build({link(0, "base"), link(1, "arm", "arm")});
  ASSERT_EQ(o.diagnostics.size(), 1u);
  EXPECT_EQ(o.diagnostics[0].message, "link 'arm' cannot be its own parent");
}

TEST(LinkTree, TheFirstLinkIsTheRoot) {
  const Outcome o = build({link(0, "base", "arm"), link(1, "arm")});
  ASSERT_EQ(o.diagnostics.size(), 1u);
  EXPECT_EQ(o.diagnostics[0].where.line, 1);
  EXPECT_EQ(o.diagnostics[0].message,
            "the first link 'base' is the root and has no parent; place it in the world with "
            "'figure.root'");
}

TEST(LinkTree, ACycleIsReportedAtItsFirstMemberThatNamesAParent) {
  // a names c, b's omitted parent is a, c names b: a -> c -> b -> a, apart from the root.
  const Outcome o = build({link(0, "base"), link(1, "a", "c"), link(2, "b"), link(3, "c", "b")});
  EXPECT_FALSE(o.tree);
  ASSERT_EQ(o.diagnostics.size(), 1u);
  EXPECT_EQ(o.diagnostics[0].where.line, 2);
  EXPECT_EQ(o.diagnostics[0].message,
            "link 'a' is part of a cycle of parents: a figure must be a tree");
  EXPECT_EQ(
      o.diagnostics[0].notes,
      (std::vector<std::string>{"the cycle, each link followed by its parent: a -> c -> b -> a"}));
}

}  // namespace
}  // namespace articula::scene
