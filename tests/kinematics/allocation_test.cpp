// forwardKinematics allocates nothing: every global operator new and delete of this test binary is
// replaced by a counting version (malloc/free underneath, so AddressSanitizer still sees them), and
// the count over many calls must be zero.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "kinematics/figure.hpp"
#include "robots.hpp"

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void* allocate(std::size_t size, std::size_t alignment) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* memory = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    memory = std::malloc(size);
  } else {
    // aligned_alloc wants a size that is a multiple of the alignment.
    memory = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  }
  return memory;
}

void* allocateOrThrow(std::size_t size, std::size_t alignment) {
  void* memory = allocate(size, alignment);
  if (memory == nullptr) throw std::bad_alloc();
  return memory;
}

}  // namespace

// GCC 12 at -O1 and above, once it inlines these replacements into their callers, reports the
// free() in operator delete as mismatched with operator new; both are this file's malloc/free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  return allocateOrThrow(size, 0);
}
void* operator new[](std::size_t size) {
  return allocateOrThrow(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a) {
  return allocateOrThrow(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return allocateOrThrow(size, static_cast<std::size_t>(a));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size, 0);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}

#pragma GCC diagnostic pop

namespace articula::kinematics::test {
namespace {

// Counts the allocations made while `work` runs.
template <typename Work>
long allocationsDuring(Work&& work) {
  allocations = 0;
  counting = true;
  work();
  counting = false;
  return allocations.load();
}

TEST(Allocation, TheCounterSeesAnAllocation) {
  // Guards the guard: a direct call of operator new cannot be elided the way a new-expression can.
  void* volatile sink = nullptr;
  EXPECT_EQ(allocationsDuring([&] { sink = ::operator new(64); }), 1);
  ::operator delete(sink);
}

TEST(Allocation, ForwardKinematicsAllocatesNothing) {
  // A DH arm (identity X_PJ, general X_JL) and a tree with general axes, prismatic and fixed
  // joints.
  const Figure ur5Figure = figureFromTable(ur5(), Convention::Standard);
  std::vector<LinkSpec> specs{{"root", -1, {}, std::nullopt}};
  for (int i = 1; i < 30; ++i) {
    Joint joint;
    joint.type = i % 5 == 0   ? JointType::Fixed
                 : i % 3 == 0 ? JointType::Prismatic
                              : JointType::Revolute;
    joint.X_PJ =
        Eigen::Translation3d(0.1, 0.0, 0.05) * Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitY());
    joint.axis = Eigen::Vector3d(1.0, i % 2, 0.5).normalized();
    specs.push_back({"link" + std::to_string(i), i % 7 == 0 ? 0 : i - 1, joint, std::nullopt});
  }
  const Figure tree(std::move(specs));

  for (const Figure* figure : {&ur5Figure, &tree}) {
    std::vector<double> q(static_cast<size_t>(figure->dof()), 0.3);
    std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure->linkCount()));
    const long count = allocationsDuring([&] {
      for (int call = 0; call < 100; ++call) {
        q[0] += 1e-3;
        forwardKinematics(*figure, Eigen::Isometry3d::Identity(), q, X_WL);
      }
    });
    EXPECT_EQ(count, 0) << "allocations in 100 calls on a figure of " << figure->linkCount()
                        << " links";
  }
}

}  // namespace
}  // namespace articula::kinematics::test
