#pragma once
// Counting heap allocations: the program that links counting_allocator.cpp (the CMake target
// articula::counting_allocator) replaces every global operator new and delete with a version that
// counts each allocation (malloc/free underneath, so AddressSanitizer still sees them). A test
// asserts that code allocates nothing; a benchmark reports allocations per call.
// Operator new can be replaced once per program: link the target into an executable, never into a
// library.

namespace articula::test {

// Allocations by any form of operator new (plain, array, aligned, nothrow) since the program
// started, counted with a relaxed atomic increment; safe to read from any thread.
long allocationCount();

// The allocations made while `work` runs (on this or any other thread).
template <typename Work>
long allocationsDuring(Work&& work) {
  const long before = allocationCount();
  work();
  return allocationCount() - before;
}

}  // namespace articula::test
