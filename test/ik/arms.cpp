#include "test/ik/ik_test_util.hpp"

namespace ace::ik::test {
namespace {
const Arms kArms;
}  // namespace

const Arms& arms() {
  return kArms;
}

}  // namespace ace::ik::test
