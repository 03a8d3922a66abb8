#include "firmware_like/alloc_guard.hpp"

#include <CppUTest/TestHarness.h>

#include <cstdlib>
#include <memory>
#include <vector>

TEST_GROUP(AllocGuard){};

TEST(AllocGuard, IsActiveInTestBinaries) {
  CHECK_TRUE(ace::alloc::guard_active());
}

TEST(AllocGuard, CatchesOperatorNew) {
  ace::alloc::Scope scope;
  auto p = std::make_unique<int>(42);
  CHECK_EQUAL(42, *p);
  CHECK_EQUAL(1u, scope.allocations());
}

TEST(AllocGuard, CatchesMallocAndVectorGrowth) {
  ace::alloc::Scope scope;
  // volatile keeps the compiler from eliding the malloc/free pair.
  void* volatile raw = std::malloc(16);
  std::free(raw);
  std::vector<int> v;
  v.push_back(1);
  CHECK_EQUAL(2u, scope.allocations());
}

TEST(AllocGuard, CountsNothingForStackWork) {
  ace::alloc::Scope scope;
  int sum = 0;
  for (int i = 0; i < 1000; ++i) sum += i;
  CHECK_EQUAL(499500, sum);
  CHECK_EQUAL(0u, scope.allocations());
}
