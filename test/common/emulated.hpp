#pragma once
// Whether this test binary runs under a user-mode emulator (the cross Makefile exports
// ACE_EMULATED=qemu-aarch64 for `make CROSS=aarch64-linux-gnu- test`). Tests whose work is
// dominated by model inference run a stated frame subset there: a full-model frame takes about
// a second under qemu-aarch64, against 5 ms on the host.

#include <cstdlib>

namespace ace::test_support {

inline const char* emulator_name() {
  const char* e = std::getenv("ACE_EMULATED");
  return e != nullptr && *e != '\0' ? e : nullptr;
}

inline bool under_emulator() {
  return emulator_name() != nullptr;
}

}  // namespace ace::test_support
