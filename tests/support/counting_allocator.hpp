#pragma once
// A counting replacement of the global allocation functions, for tests that
// promise "allocates nothing" (the per-step path: automaton → controller →
// exact motion; DESIGN.md).
//
// Linking the object library viabot_counting_allocator into a test replaces
// the C allocator (malloc, calloc, realloc, free, memalign, aligned_alloc,
// posix_memalign: Eigen's heap goes through these) and every form of
// ::operator new and ::operator delete ([new.delete]: plain, array, nothrow,
// aligned, sized) with versions that count, per thread, how many allocations
// and deallocations this thread made and how many bytes it asked for. One
// operator new is one allocation (it counts once, in malloc). Counters are
// thread_local, so work that GoogleTest or another thread does never shows up
// in the thread under test.
//
// Under AddressSanitizer, which owns malloc, only operator new is counted;
// counts_malloc() tells, so that a test can say what it checked. Under
// valgrind, which replaces both layers with its own, nothing is counted and
// counting_allocator_linked() is false: a zero-allocation test should
// ASSERT_TRUE(counting_allocator_linked()) first.
//
// Use:
//   viabot::testing::AllocationCounter counter;   // starts at zero
//   robot.step(...);
//   EXPECT_EQ(counter.allocations(), 0u);
//
// The compiler may elide a new/delete pair it can see entirely
// ([expr.new]/10); code under test whose result escapes is not affected.
#include <cstddef>

namespace viabot::testing {

/// What the calling thread has allocated since its last reset.
struct AllocationCounts {
  std::size_t allocations = 0;    // calls of any operator new that succeeded
  std::size_t deallocations = 0;  // calls of any operator delete with a non-null pointer
  std::size_t bytes = 0;          // sum of the sizes asked of operator new
};

/// The calling thread's counts since its last reset_allocation_counts().
AllocationCounts allocation_counts() noexcept;
/// Sets the calling thread's counts to zero.
void reset_allocation_counts() noexcept;
/// True when malloc and its family are counted too (glibc, no sanitizer).
bool counts_malloc() noexcept;
/// True when the counting operators are the ones linked into this program
/// (they are, whenever this header's library is linked: a self-check).
bool counting_allocator_linked() noexcept;

/// Counts the allocations of the calling thread from its construction on,
/// without disturbing the thread's running totals (nesting works).
class AllocationCounter {
 public:
  AllocationCounter() noexcept : start_(allocation_counts()) {}
  std::size_t allocations() const noexcept {
    return allocation_counts().allocations - start_.allocations;
  }
  std::size_t deallocations() const noexcept {
    return allocation_counts().deallocations - start_.deallocations;
  }
  std::size_t bytes() const noexcept { return allocation_counts().bytes - start_.bytes; }
  /// Starts counting afresh from now.
  void restart() noexcept { start_ = allocation_counts(); }

 private:
  AllocationCounts start_;
};

}  // namespace viabot::testing
