#pragma once
// Thin non-blocking TCP helpers for the xArm client and its mock. IPv4 only.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "firmware_like/clock.hpp"
#include "hal/robot/robot_error.hpp"

namespace ace::xarm::tcp {

// Connects within `timeout`. Returns a non-blocking socket with TCP_NODELAY, or -1 with the
// named reason (ConnectRefused, ConnectTimeout, ConnectFailed) and a message saying why.
int connect_to(const std::string& host, std::uint16_t port, Nanos timeout, robot::RobotError& error,
               std::string& message);

// Listens on 127.0.0.1:`port` (0 picks a free port, written to `bound`). Non-blocking.
int listen_loopback(std::uint16_t port, std::uint16_t& bound, std::string& message);
// Accepts one pending connection (non-blocking, TCP_NODELAY); -1 when none.
int accept_client(int listen_fd) noexcept;

enum class Io : std::uint8_t { Ok, WouldBlock, Closed, Error };

// Reads what is available, at most out.size() bytes.
Io receive(int fd, std::span<std::uint8_t> out, std::size_t& got) noexcept;
// Writes what the socket takes now, never raising SIGPIPE.
Io send_some(int fd, std::span<const std::uint8_t> bytes, std::size_t& sent) noexcept;
// Waits up to `timeout` for `fd` to become readable; false on timeout.
bool wait_readable(int fd, Nanos timeout) noexcept;
void close_fd(int& fd) noexcept;

}  // namespace ace::xarm::tcp
