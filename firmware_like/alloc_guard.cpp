// Allocation counting: see alloc_guard.hpp for the why.

#include "firmware_like/alloc_guard.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>

#include <unistd.h>

// GCC names its sanitizers with __SANITIZE_*__; clang (14) only through __has_feature. Missing
// either would put glibc's allocator under the sanitizer's, and frees would cross the two.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ACE_ALLOC_VIA_SANITIZER_HOOKS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ACE_ALLOC_VIA_SANITIZER_HOOKS 1
#endif
#endif
#ifndef ACE_ALLOC_VIA_SANITIZER_HOOKS
#define ACE_ALLOC_VIA_SANITIZER_HOOKS 0
#endif

namespace {

// initial-exec: the counters must be reachable from inside malloc without the TLS machinery
// itself allocating.
__attribute__((tls_model("initial-exec"))) thread_local std::uint64_t t_allocations = 0;
__attribute__((tls_model("initial-exec"))) thread_local std::uint64_t t_frees = 0;
std::atomic<std::uint64_t> g_allocations{0};
std::atomic<bool> g_active{false};

inline void count_allocation() noexcept {
  ++t_allocations;
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
inline void count_free() noexcept {
  ++t_frees;
}

}  // namespace

namespace ace::alloc {
std::uint64_t thread_allocations() noexcept {
  return t_allocations;
}
std::uint64_t thread_frees() noexcept {
  return t_frees;
}
std::uint64_t process_allocations() noexcept {
  return g_allocations.load(std::memory_order_relaxed);
}
bool guard_active() noexcept {
  return g_active.load(std::memory_order_relaxed);
}
}  // namespace ace::alloc

#if ACE_ALLOC_VIA_SANITIZER_HOOKS

extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void on_malloc(const volatile void*, std::size_t) {
  count_allocation();
}
void on_free(const volatile void* p) {
  if (p != nullptr) count_free();
}
__attribute__((constructor(101))) void install_hooks() {
  if (__sanitizer_install_malloc_and_free_hooks(on_malloc, on_free) != 0) {
    g_active.store(true, std::memory_order_relaxed);
  }
}
}  // namespace

#else  // glibc's documented malloc replacement, forwarding to its own allocator.

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count_allocation();
  return __libc_realloc(p, size);
}
void free(void* p) {
  if (p != nullptr) count_free();
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  count_allocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr && size != 0) return ENOMEM;
  *out = p;
  return 0;
}
void* valloc(std::size_t size) {
  count_allocation();
  return __libc_memalign(static_cast<std::size_t>(getpagesize()), size);
}
}  // extern "C"

namespace {
__attribute__((constructor(101))) void mark_active() {
  g_active.store(true, std::memory_order_relaxed);
}
}  // namespace

#endif
