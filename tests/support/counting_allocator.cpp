// Replacement allocation functions that count per thread; see
// counting_allocator.hpp. They must be defined exactly once in a program,
// hence a .cpp in an object library.
//
// Two layers are replaced:
//  - the C allocator (malloc, calloc, realloc, free, and the aligned forms),
//    as glibc allows a program to do ("Replacing malloc" in its manual),
//    forwarding to glibc's own allocator through its exported __libc_*
//    entry points. This is what catches Eigen, which allocates with malloc.
//  - the global ::operator new/delete in all their forms ([new.delete]),
//    forwarding to malloc/free.
// Under AddressSanitizer (or another sanitizer that owns malloc) the C layer
// is left to the sanitizer and operator new counts by itself.
#include "support/counting_allocator.hpp"

#include <cerrno>
#include <cstdlib>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define VIABOT_SANITIZER_OWNS_MALLOC 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VIABOT_SANITIZER_OWNS_MALLOC 1
#endif
#if defined(__GLIBC__) && !defined(VIABOT_SANITIZER_OWNS_MALLOC)
#define VIABOT_COUNT_MALLOC 1
#else
#define VIABOT_COUNT_MALLOC 0
#endif

namespace {

// Trivially constructible, initial-exec thread_locals: touching them never
// allocates (no dynamic initialization, no lazy TLS block), so malloc itself
// can use them at any moment of a thread's life.
#define VIABOT_TLS thread_local constinit __attribute__((tls_model("initial-exec")))
VIABOT_TLS std::size_t t_allocations = 0;
VIABOT_TLS std::size_t t_deallocations = 0;
VIABOT_TLS std::size_t t_bytes = 0;
#undef VIABOT_TLS

inline void count_allocation(std::size_t size) noexcept {
  ++t_allocations;
  t_bytes += size;
}
inline void count_deallocation() noexcept { ++t_deallocations; }

}  // namespace

#if VIABOT_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  void* p = __libc_malloc(size);
  if (p != nullptr) count_allocation(size);
  return p;
}
void* calloc(std::size_t count, std::size_t size) {
  void* p = __libc_calloc(count, size);
  if (p != nullptr) count_allocation(count * size);  // no overflow: calloc succeeded
  return p;
}
void* realloc(void* old, std::size_t size) {
  void* p = __libc_realloc(old, size);
  if (p != nullptr) count_allocation(size);
  if (old != nullptr && (p != nullptr || size == 0)) count_deallocation();
  return p;
}
void free(void* p) {
  if (p == nullptr) return;
  count_deallocation();
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  if (p != nullptr) count_allocation(size);
  return p;
}
void* aligned_alloc(std::size_t alignment, std::size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace {

void* allocate(std::size_t size, std::size_t alignment) noexcept {
  if (size == 0) size = 1;  // operator new(0) must return a unique pointer
  void* p = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    p = std::malloc(size);
  } else if (posix_memalign(&p, alignment, size) != 0) {
    p = nullptr;
  }
  if (!VIABOT_COUNT_MALLOC && p != nullptr) count_allocation(size);  // else malloc counted
  return p;
}

void* allocate_or_throw(std::size_t size, std::size_t alignment) {
  for (;;) {
    if (void* p = allocate(size, alignment)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void release(void* p) noexcept {
  if (p == nullptr) return;
  if (!VIABOT_COUNT_MALLOC) count_deallocation();  // else free counts
  std::free(p);
}

constexpr std::size_t kDefault = alignof(std::max_align_t);

}  // namespace

namespace viabot::testing {

AllocationCounts allocation_counts() noexcept { return {t_allocations, t_deallocations, t_bytes}; }

void reset_allocation_counts() noexcept {
  t_allocations = 0;
  t_deallocations = 0;
  t_bytes = 0;
}

bool counts_malloc() noexcept { return VIABOT_COUNT_MALLOC != 0; }

bool counting_allocator_linked() noexcept {
  // One allocation through the replaceable function must show up. volatile
  // keeps the pair from being elided.
  const std::size_t before = t_allocations;
  void* volatile p = ::operator new(1);
  ::operator delete(p);
  return t_allocations == before + 1;
}

}  // namespace viabot::testing

// The signatures are fixed by the standard.
void* operator new(std::size_t n) { return allocate_or_throw(n, kDefault); }
void* operator new[](std::size_t n) { return allocate_or_throw(n, kDefault); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, kDefault); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, kDefault); }
void* operator new(std::size_t n, std::align_val_t a) {
  return allocate_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocate_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, static_cast<std::size_t>(a));
}

void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
