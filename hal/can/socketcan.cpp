#include "hal/can/socketcan.hpp"

#include "hal/can/error_frame.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace ace::can {

namespace {
std::string errno_text(int err) {
  return std::string(std::strerror(err));
}
}  // namespace

SocketCan::~SocketCan() {
  close();
}

void SocketCan::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status SocketCan::open(const SocketCanOptions& options) {
  close();
  interface_ = options.interface;
  fd_mode_ = options.fd;
  state_ = BusState::Active;
  counters_ = {};
  const std::string name = "CAN interface '" + interface_ + "'";
  if (interface_.empty() || interface_.size() >= IFNAMSIZ) {
    return Status::error(name + ": interface names are 1 to " + std::to_string(IFNAMSIZ - 1) +
                         " characters");
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    return Status::error(name + ": this kernel offers no SocketCAN (socket(PF_CAN) failed: " +
                         errno_text(err) + "); load the drivers with 'modprobe can_raw'");
  }
  fd_ = fd;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface_.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
    const int err = errno;
    close();
    return Status::error(name + " does not exist (" + errno_text(err) +
                         "); list interfaces with 'ip -details link show type can', or make a "
                         "virtual bus with 'ip link add dev " +
                         interface_ + " type vcan && ip link set " + interface_ + " up'");
  }
  const int index = ifr.ifr_ifindex;
  if (::ioctl(fd_, SIOCGIFFLAGS, &ifr) == 0 && (ifr.ifr_flags & IFF_UP) == 0) {
    close();
    return Status::error(name + " is down; bring it up with 'ip link set " + interface_ +
                         " up type can bitrate 1000000' (or without the can options for vcan)");
  }
  if (fd_mode_) {
    if (::ioctl(fd_, SIOCGIFMTU, &ifr) == 0 && ifr.ifr_mtu != CANFD_MTU) {
      close();
      return Status::error(name + " has MTU " + std::to_string(ifr.ifr_mtu) +
                           ", not the CAN FD MTU " + std::to_string(CANFD_MTU) +
                           "; enable FD with 'ip link set " + interface_ +
                           " type can bitrate 1000000 dbitrate 5000000 fd on'");
    }
    const int on = 1;
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      const int err = errno;
      close();
      return Status::error(name + ": CAN FD frames refused (" + errno_text(err) + ")");
    }
  }
  const can_err_mask_t errors = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_ACK | CAN_ERR_BUSOFF |
                                CAN_ERR_BUSERROR | CAN_ERR_RESTARTED;
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) < 0) {
    const int err = errno;
    close();
    return Status::error(name + ": cannot subscribe to error frames (" + errno_text(err) + ")");
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = index;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    const int err = errno;
    close();
    return Status::error(name + ": bind failed (" + errno_text(err) + ")");
  }
  return Status::ok();
}

Status SocketCan::set_filters(std::span<const Filter> filters) {
  if (fd_ < 0) return Status::error("CAN filters set on a closed socket");
  if (filters.size() > kMaxFilters) {
    return Status::error("at most " + std::to_string(kMaxFilters) + " CAN filters");
  }
  std::array<can_filter, kMaxFilters> raw{};
  for (std::size_t i = 0; i < filters.size(); ++i) {
    const Filter& f = filters[i];
    raw[i].can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0);
    // Matching on the EFF flag keeps standard and extended identifiers apart; RTR frames pass.
    raw[i].can_mask = f.mask | CAN_EFF_FLAG;
  }
  const auto bytes = static_cast<socklen_t>(filters.size() * sizeof(can_filter));
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.empty() ? nullptr : raw.data(),
                   bytes) < 0) {
    const int err = errno;
    return Status::error("CAN interface '" + interface_ + "': filters refused (" + errno_text(err) +
                         ")");
  }
  if (filters.empty()) {
    // No filter list means "accept all": restore the kernel's default single pass-all filter.
    can_filter all{0, 0};
    ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, &all, sizeof all);
  }
  return Status::ok();
}

SendResult SocketCan::send(const Frame& frame) noexcept {
  if (!is_valid(frame) || (frame.fd && !fd_mode_)) return SendResult::InvalidFrame;
  if (fd_ < 0) return SendResult::Error;
  if (state_ == BusState::BusOff) return SendResult::BusOff;
  canfd_frame raw{};
  raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0) | (frame.remote ? CAN_RTR_FLAG : 0);
  raw.len = frame.len;
  if (frame.fd && frame.bit_rate_switch) raw.flags = CANFD_BRS;
  std::memcpy(raw.data, frame.data.data(), frame.len);
  const std::size_t size = frame.fd ? CANFD_MTU : CAN_MTU;
  const ssize_t n = ::write(fd_, &raw, size);
  if (n == static_cast<ssize_t>(size)) {
    ++counters_.sent;
    return SendResult::Sent;
  }
  last_errno_ = n < 0 ? errno : EIO;
  if (last_errno_ == EAGAIN || last_errno_ == ENOBUFS) {
    ++counters_.tx_full;
    return SendResult::TxBufferFull;
  }
  return SendResult::Error;
}

ReceiveResult SocketCan::receive(Frame& out) noexcept {
  if (fd_ < 0) return ReceiveResult::Error;
  // Error frames are consumed here; a burst longer than this is left for the next call.
  for (int attempt = 0; attempt < 16; ++attempt) {
    canfd_frame raw{};
    const ssize_t n = ::read(fd_, &raw, sizeof raw);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return ReceiveResult::None;
      last_errno_ = errno;
      return ReceiveResult::Error;
    }
    if (n != CAN_MTU && n != CANFD_MTU) continue;  // not a frame: ignore
    if ((raw.can_id & CAN_ERR_FLAG) != 0) {
      decode_error_frame(raw.can_id & CAN_ERR_MASK,
                         std::span<const std::uint8_t>(raw.data, CAN_ERR_DLC), state_, counters_);
      continue;
    }
    out.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
    out.remote = (raw.can_id & CAN_RTR_FLAG) != 0;
    out.id = raw.can_id & (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    out.fd = n == CANFD_MTU;
    out.bit_rate_switch = out.fd && (raw.flags & CANFD_BRS) != 0;
    const std::uint8_t max = out.fd ? kFdMaxData : kClassicMaxData;
    out.len = raw.len > max ? max : raw.len;
    std::memcpy(out.data.data(), raw.data, out.len);
    ++counters_.received;
    return ReceiveResult::Frame;
  }
  return ReceiveResult::None;
}

}  // namespace ace::can
