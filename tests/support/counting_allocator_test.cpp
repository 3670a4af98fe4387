// The counting allocator counts what it must (a std::vector's buffer, an
// Eigen dynamic vector), not what it must not (fixed-size Eigen arithmetic,
// viabot's inline-storage state vectors), and only on the calling thread.
#include "support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "viabot/core/numeric.hpp"

namespace viabot::testing {
namespace {

// Keeps the optimizer from proving a value unused (and an allocation
// removable).
template <class T>
void keep(const T& value) {
  asm volatile("" : : "r"(&value) : "memory");
}

TEST(CountingAllocator, IsLinked) { EXPECT_TRUE(counting_allocator_linked()); }

TEST(CountingAllocator, CountsOneVectorAllocation) {
  AllocationCounter counter;
  {
    std::vector<double> v(100, 1.0);
    keep(v.data());
    EXPECT_EQ(counter.allocations(), 1u);
    EXPECT_EQ(counter.bytes(), 100 * sizeof(double));
    EXPECT_EQ(counter.deallocations(), 0u);
  }
  EXPECT_EQ(counter.allocations(), 1u);
  EXPECT_EQ(counter.deallocations(), 1u);
}

TEST(CountingAllocator, CountsArrayAlignedAndNothrowForms) {
  AllocationCounter counter;
  auto* a = new int[7];
  keep(a);
  delete[] a;
  struct alignas(64) Wide {
    double x[8];
  };
  auto* w = new Wide{};
  keep(w);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(w) % 64, 0u);
  delete w;
  auto* n = new (std::nothrow) double(1.0);
  keep(n);
  delete n;
  EXPECT_EQ(counter.allocations(), 3u);
  EXPECT_EQ(counter.deallocations(), 3u);
}

TEST(CountingAllocator, FixedSizeEigenArithmeticAllocatesNothing) {
  Eigen::Matrix3d m;
  m << 2, 1, 0, 1, 3, 1, 0, 1, 4;
  Eigen::Vector3d x(1.0, -2.0, 0.5);
  AllocationCounter counter;
  Eigen::Vector3d y = m * x + 0.5 * x;
  const double n = y.norm() + (m.transpose() * m).trace();
  keep(y);
  keep(n);
  EXPECT_EQ(counter.allocations(), 0u);
}

TEST(CountingAllocator, InlineStorageStateVectorAllocatesNothing) {
  AllocationCounter counter;
  StateVector q(3);
  q << 1.0, 2.0, 0.5;
  StateVector r = 2.0 * q;
  keep(r);
  EXPECT_EQ(counter.allocations(), 0u);
}

TEST(CountingAllocator, CountsADynamicEigenVector) {
  if (!counts_malloc()) GTEST_SKIP() << "malloc is the sanitizer's: only operator new is counted";
  AllocationCounter counter;
  Eigen::VectorXd v = Eigen::VectorXd::Ones(5);
  keep(v);
  EXPECT_EQ(counter.allocations(), 1u);
}

TEST(CountingAllocator, CountsPerThread) {
  reset_allocation_counts();
  std::size_t in_thread = 0;
  std::thread worker([&in_thread] {
    reset_allocation_counts();
    for (int i = 0; i < 1000; ++i) {
      auto p = std::make_unique<int>(i);
      keep(p);
    }
    in_thread = allocation_counts().allocations;
  });
  worker.join();
  EXPECT_EQ(in_thread, 1000u);
  // This thread saw only std::thread's own bookkeeping, not the worker's 1000.
  EXPECT_LT(allocation_counts().allocations, 10u);
}

TEST(CountingAllocator, CountsMallocFamily) {
  if (!counts_malloc()) GTEST_SKIP() << "malloc is the sanitizer's: only operator new is counted";
  AllocationCounter counter;
  void* a = std::malloc(16);
  void* b = std::calloc(4, 8);
  void* c = std::aligned_alloc(64, 128);
  keep(a);
  keep(b);
  keep(c);
  a = std::realloc(a, 4096);
  keep(a);
  std::free(a);
  std::free(b);
  std::free(c);
  EXPECT_EQ(counter.allocations(), 4u);
  EXPECT_EQ(counter.deallocations(), 4u);
  EXPECT_EQ(counter.bytes(), 16u + 32u + 128u + 4096u);
}

TEST(CountingAllocator, CountersNest) {
  AllocationCounter outer;
  auto a = std::make_unique<int>(1);
  AllocationCounter inner;
  auto b = std::make_unique<int>(2);
  keep(a);
  keep(b);
  EXPECT_EQ(outer.allocations(), 2u);
  EXPECT_EQ(inner.allocations(), 1u);
}

}  // namespace
}  // namespace viabot::testing
