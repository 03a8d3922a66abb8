#pragma once
// Raw 8N1 serial port for half-duplex servo buses (U2D2). open() may allocate and returns clear
// messages; after it, read/write/reopen never allocate and every wait is bounded by a deadline.

#include <climits>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "firmware_like/status.hpp"
#include "hal/serial/usb_latency.hpp"

namespace ace::serial {

// CLOCK_MONOTONIC in nanoseconds; every deadline here is on this clock.
std::int64_t monotonic_ns() noexcept;

enum class IoError : std::uint8_t {
  kOk = 0,
  kTimeout,   // deadline passed before the operation completed
  kPortLost,  // device vanished: read returned 0, EIO/ENXIO, or poll reported a hang-up
  kNotOpen,
  kSystem,  // any other errno (kept in last_errno())
};

const char* io_error_name(IoError e) noexcept;

// The advice open() gives for an errno from open(2) (missing device, permissions, busy).
std::string open_error_advice(int err, const std::string& path);

struct IoResult {
  std::size_t bytes = 0;
  IoError error = IoError::kOk;
  bool ok() const { return error == IoError::kOk; }
};

struct SerialOptions {
  std::uint32_t baud = 57600;
  std::string sysfs_root = "/sys";  // for the latency-timer check
};

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens `path` (e.g. /dev/serial/by-id/usb-FTDI_...), resolving symlinks to the real device,
  // sets raw 8N1 at options.baud and verifies the applied rate.
  Status open(const std::string& path, const SerialOptions& options);
  // Closes and opens the same path again with the same settings. Allocation-free, for automatic
  // reconnection from a per-cycle caller; returns false while the device is still absent.
  bool reopen() noexcept;
  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }

  // Writes all of `bytes` before `deadline_ns`.
  IoResult write_all(std::span<const std::uint8_t> bytes, std::int64_t deadline_ns) noexcept;
  // Waits until at least one byte is available or the deadline passes, then reads what is there.
  IoResult read_some(std::span<std::uint8_t> out, std::int64_t deadline_ns) noexcept;
  // Drops unread input (stale bytes of an earlier, abandoned reply).
  void discard_input() noexcept;

  // A sentence for logs about a failed read or write (allocates: not for the per-cycle path).
  std::string describe(IoError e) const;

  const std::string& requested_path() const { return requested_; }
  // The device the path resolved to (e.g. /dev/ttyUSB0), valid since the last (re)open.
  const char* device_path() const { return device_; }
  std::uint32_t baud() const { return baud_; }
  const LatencyTimerCheck& latency_timer() const { return latency_; }
  int last_errno() const { return last_errno_; }
  int fd() const { return fd_; }

 private:
  // Opens and configures; on failure returns an errno-like code and leaves the port closed.
  int open_configured(std::uint32_t& applied) noexcept;

  int fd_ = -1;
  int last_errno_ = 0;
  std::uint32_t baud_ = 0;
  std::string requested_;
  char device_[PATH_MAX] = {};
  LatencyTimerCheck latency_;
};

}  // namespace ace::serial
