#pragma once
// Creates virtual CAN interfaces inside the test VM through rtnetlink, so the tests need no
// `ip` tool: the equivalent of `ip link add dev NAME type vcan; ip link set NAME mtu M up`.

#include <string>

namespace ace::test {

// Returns an empty string on success, else what failed.
std::string add_vcan(const std::string& name);
std::string set_link(const std::string& name, bool up, int mtu = 0);

}  // namespace ace::test

namespace ace::test {

// The VM's /dev is a bare devtmpfs: mounts devpts on /dev/pts so that pseudo-terminals (the
// servo-bus emulator, a simulated serial device) can be opened. Empty string on success.
std::string ensure_devpts();

}  // namespace ace::test
