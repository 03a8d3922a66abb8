#pragma once
// Which sanitizer this test binary was built with. GCC names its sanitizers with
// __SANITIZE_*__, clang only through __has_feature: both are looked at here, once, so a test
// that shortens its run or leaves a case out under a sanitizer does so in either compiler.
//
// ACE_TEST_UNDER_ASAN / ACE_TEST_UNDER_TSAN are for tests left out of a build whole (#ifndef);
// the functions are for tests that only shorten what they do.

#if defined(__SANITIZE_ADDRESS__)
#define ACE_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ACE_TEST_UNDER_ASAN 1
#endif
#endif

#if defined(__SANITIZE_THREAD__)
#define ACE_TEST_UNDER_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define ACE_TEST_UNDER_TSAN 1
#endif
#endif

namespace ace::test_support {

constexpr bool address_sanitized() {
#ifdef ACE_TEST_UNDER_ASAN
  return true;
#else
  return false;
#endif
}

constexpr bool thread_sanitized() {
#ifdef ACE_TEST_UNDER_TSAN
  return true;
#else
  return false;
#endif
}

// Code under a sanitizer runs several times slower: inference-bound tests play fewer frames.
constexpr bool sanitized_build() {
  return address_sanitized() || thread_sanitized();
}

}  // namespace ace::test_support
