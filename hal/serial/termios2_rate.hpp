#pragma once
// Baud rates through termios2 + BOTHER, so any rate (standard or not) is one code path. Lives
// apart from <termios.h> users because <asm/termbits.h> redefines the same structs.

#include <cstdint>

namespace ace::serial {

// Sets input and output rate of `fd` to `baud`. Returns 0 or an errno value.
int set_rate_termios2(int fd, std::uint32_t baud) noexcept;
// Reads back the output rate the driver applied. Returns 0 or an errno value.
int get_rate_termios2(int fd, std::uint32_t& baud) noexcept;

}  // namespace ace::serial
