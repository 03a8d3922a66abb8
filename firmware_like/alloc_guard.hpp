#pragma once
// Allocation accounting for proving that hot paths never touch the heap.
//
// Every allocation made through malloc, calloc, realloc, the aligned allocators or any
// operator new is counted per thread and globally. In normal builds this works by interposing
// malloc and friends (operator new ends in malloc in libstdc++ and in CppUTest alike); under
// ASan or TSan, whose runtimes own malloc, it installs the sanitizer's allocation hooks.

#include <cstdint>

namespace ace::alloc {

// Allocations (not frees) made by the calling thread since it started.
std::uint64_t thread_allocations() noexcept;
// Frees made by the calling thread since it started.
std::uint64_t thread_frees() noexcept;
// Allocations made by every thread of the process since start.
std::uint64_t process_allocations() noexcept;
// True when the counting hooks are active in this binary.
bool guard_active() noexcept;

// Counts the calling thread's allocations between construction and allocations().
class Scope {
 public:
  Scope() noexcept : start_(thread_allocations()) {}
  std::uint64_t allocations() const noexcept { return thread_allocations() - start_; }

 private:
  std::uint64_t start_;
};

// Counts every thread's allocations between construction and allocations(); used where the
// hot path runs on threads the caller does not own (the executive's loop threads).
class ProcessScope {
 public:
  ProcessScope() noexcept : start_(process_allocations()) {}
  std::uint64_t allocations() const noexcept { return process_allocations() - start_; }

 private:
  std::uint64_t start_;
};

}  // namespace ace::alloc
