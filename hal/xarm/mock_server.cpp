#include "hal/xarm/mock_server.hpp"

#include "firmware_like/thread_plan.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "hal/xarm/tcp.hpp"

namespace ace::xarm {

namespace {
constexpr std::size_t kMaxClients = 4;
}

MockServer::~MockServer() {
  stop();
}

Status MockServer::start(const MockServerOptions& options) {
  if (running_) return Status::error("xarm mock: already running");
  if (!(options.report_hz > 0 && options.report_hz <= 1000)) {
    return Status::error("xarm mock: report rate must be in (0, 1000] Hz");
  }
  options_ = options;
  controller_ = MockController(options.controller);
  requests_ = reports_sent_ = 0;
  malformed_ = 0;
  truncate_ = false;
  stall_until_ = 0;
  reports_paused_ = false;
  if (!(options.normal_hz > 0 && options.normal_hz <= 1000)) {
    return Status::error("xarm mock: normal report rate must be in (0, 1000] Hz");
  }
  std::string message;
  control_listen_ = tcp::listen_loopback(options.control_port, control_port_, message);
  if (control_listen_ < 0) return Status::error("xarm mock: control port: " + message);
  const std::array<std::uint16_t, kChannels> ports{options.report_port, options.normal_port,
                                                   options.rich_port};
  const std::array<double, kChannels> rates{options.report_hz, options.normal_hz,
                                            options.normal_hz};
  static constexpr std::array<const char*, kChannels> kNames{"real-time", "normal", "rich"};
  for (std::size_t i = 0; i < kChannels; ++i) {
    Channel& ch = channels_[i];
    ch.listen = tcp::listen_loopback(ports[i], ch.port, message);
    if (ch.listen < 0) {
      close_listeners();
      return Status::error(std::string("xarm mock: ") + kNames[i] + " report port: " + message);
    }
    ch.period = static_cast<Nanos>(1e9 / rates[i]);
    ch.next_tick = monotonic_now() + ch.period;
  }
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) {
    close_listeners();
    return Status::error(std::string("xarm mock: eventfd: ") + std::strerror(errno));
  }
  running_ = true;
  thread_ = std::thread([this] {
    // On the control loop's path in the simulated rig: a late emulator must not look like a
    // failing device.
    (void)rt::apply_thread_class(rt::ThreadClass::kDevice, "xarm_mock");
    run();
  });
  return Status::ok();
}

void MockServer::stop() {
  if (!running_.exchange(false)) return;
  wake();
  if (thread_.joinable()) thread_.join();
  close_all();
  close_listeners();
  tcp::close_fd(wake_fd_);
}

void MockServer::close_listeners() {
  tcp::close_fd(control_listen_);
  for (Channel& ch : channels_) tcp::close_fd(ch.listen);
}

void MockServer::wake() {
  const std::uint64_t one = 1;
  if (wake_fd_ >= 0) (void)!::write(wake_fd_, &one, sizeof one);
}

void MockServer::inject_error(std::uint8_t code) {
  std::lock_guard lock(mutex_);
  controller_.inject_error(code);
}

void MockServer::inject_warning(std::uint8_t code) {
  std::lock_guard lock(mutex_);
  controller_.inject_warning(code);
}

void MockServer::drop_connections() {
  drop_requested_ = true;
  wake();
  // Returns once the thread has closed them, so the caller's next step sees the close.
  while (drop_requested_ && running_) std::this_thread::yield();
}

void MockServer::malformed_replies(int count) {
  std::lock_guard lock(mutex_);
  malformed_ = count;
}

void MockServer::malformed_reports(int count) {
  std::lock_guard lock(mutex_);
  malformed_reports_ = count;
}

void MockServer::truncate_next_reply() {
  std::lock_guard lock(mutex_);
  truncate_ = true;
}

void MockServer::stall(Nanos duration) {
  std::lock_guard lock(mutex_);
  stall_until_ = monotonic_now() + duration;
}

void MockServer::pause_reports(bool paused) {
  std::lock_guard lock(mutex_);
  reports_paused_ = paused;
}

void MockServer::misreport_joint(int joint, double value) {
  std::lock_guard lock(mutex_);
  misreported_joint_ = joint < static_cast<int>(kJoints) ? joint : -1;
  misreported_value_ = value;
}

MockSnapshot MockServer::snapshot() const {
  std::lock_guard lock(mutex_);
  MockSnapshot s;
  s.state = controller_.state();
  s.mode = controller_.mode();
  s.motion_enabled = controller_.motion_enabled();
  s.error_code = controller_.error_code();
  s.warning_code = controller_.warning_code();
  s.joints = controller_.joints();
  s.target = controller_.target();
  s.servo_commands = controller_.servo_commands();
  s.heartbeats = controller_.heartbeats();
  s.requests = requests_;
  s.reports_sent = reports_sent_;
  s.control_clients = control_count_;
  s.report_clients = report_count_;
  return s;
}

void MockServer::close_all() {
  for (auto& c : control_clients_) tcp::close_fd(c->fd);
  control_clients_.clear();
  for (Channel& ch : channels_) {
    for (auto& c : ch.clients) tcp::close_fd(c->fd);
    ch.clients.clear();
  }
  control_count_ = 0;
  report_count_ = 0;
}

void MockServer::accept_all(int listen_fd, std::vector<std::unique_ptr<Client>>& clients) {
  for (int fd; (fd = tcp::accept_client(listen_fd)) >= 0;) {
    if (clients.size() >= kMaxClients) {
      ::close(fd);
      continue;
    }
    auto c = std::make_unique<Client>();
    c->fd = fd;
    clients.push_back(std::move(c));
  }
}

void MockServer::send_reply(Client& c, std::span<std::uint8_t> reply) {
  if (c.muted) return;
  std::size_t size = reply.size();
  if (malformed_ > 0) {
    --malformed_;
    reply[3] = 0x7E;  // protocol id no client accepts
  }
  if (truncate_) {
    truncate_ = false;
    c.muted = true;
    size /= 2;
  }
  std::size_t sent = 0;
  if (tcp::send_some(c.fd, reply.first(size), sent) != tcp::Io::Ok) tcp::close_fd(c.fd);
}

void MockServer::serve_control(Client& c) {
  std::array<std::uint8_t, 1024> chunk{};
  for (int reads = 0; reads < 16 && c.fd >= 0; ++reads) {
    std::size_t got = 0;
    const tcp::Io io = tcp::receive(c.fd, chunk, got);
    if (io == tcp::Io::WouldBlock) return;
    if (io != tcp::Io::Ok) {
      tcp::close_fd(c.fd);
      return;
    }
    std::span<const std::uint8_t> rest(chunk.data(), got);
    while (!rest.empty() && c.fd >= 0) {
      rest = rest.subspan(c.assembler.feed(rest));
      std::span<const std::uint8_t> frame;
      for (AssembleEvent e;
           c.fd >= 0 && (e = c.assembler.next(frame)) != AssembleEvent::NeedMore;) {
        if (e == AssembleEvent::Malformed) {
          tcp::close_fd(c.fd);  // a controller drops a client that is out of step
          break;
        }
        Request req;
        if (decode_request(frame, req) != FrameError::None) continue;
        if (req.protocol == kProtocolHeartbeat && options_.answer_heartbeats) {
          std::array<std::uint8_t, kMaxControlFrame> echo{};
          std::copy(frame.begin(), frame.end(), echo.begin());
          send_reply(c, std::span(echo).first(frame.size()));
        }
        std::array<std::uint8_t, kMaxControlFrame> reply{};
        const std::size_t n = controller_.handle(req, reply);
        ++requests_;
        if (n > 0) send_reply(c, std::span(reply).first(n));
      }
    }
  }
}

void MockServer::send_reports(std::size_t channel) {
  std::array<std::uint8_t, kRichReportSize> storage{};
  Report report = controller_.report();
  if (misreported_joint_ >= 0)
    report.joints[static_cast<std::size_t>(misreported_joint_)] = misreported_value_;
  std::size_t n = 0;
  if (channel == kRealTime) {
    n = encode_real_report(report, storage);
  } else if (channel == kNormal) {
    n = encode_normal_report(report, storage);
  } else {
    RichReportInfo info;
    const char* version = controller_.options().version;
    const char* v = std::strrchr(version, ',');  // the rich report carries the version only
    info.firmware = v != nullptr ? v + 1 : version;
    n = encode_rich_report(report, info, storage);
  }
  const std::span<std::uint8_t> bytes = std::span(storage).first(n);
  if (malformed_reports_ > 0 && channel == kRealTime) {
    --malformed_reports_;
    bytes[0] = 0xFF;  // the u32 total length: far beyond any report
  }
  ++report_sequence_;
  for (auto& c : channels_[channel].clients) {
    if (c->fd < 0) continue;
    // A split point that wanders through the frame, so every boundary gets exercised.
    const std::size_t cut =
        options_.split_reports ? 1 + (report_sequence_ * 37) % (bytes.size() - 1) : bytes.size();
    std::size_t sent = 0;
    tcp::Io io = tcp::send_some(c->fd, bytes.first(cut), sent);
    if (io == tcp::Io::Ok && cut < bytes.size()) {
      io = tcp::send_some(c->fd, bytes.subspan(cut), sent);
    }
    // A client that does not keep up is dropped rather than fed half a report.
    if (io != tcp::Io::Ok) tcp::close_fd(c->fd);
  }
  if (channel == kRealTime) ++reports_sent_;
}

void MockServer::run() {
  Nanos last_advance = monotonic_now();
  std::vector<pollfd> fds;
  while (running_) {
    if (drop_requested_) {
      close_all();
      drop_requested_ = false;
    }
    Nanos now = monotonic_now();
    bool stalled;
    {
      std::lock_guard lock(mutex_);
      stalled = now < stall_until_;
    }
    fds.clear();
    fds.push_back({wake_fd_, POLLIN, 0});
    fds.push_back({control_listen_, POLLIN, 0});
    for (Channel& ch : channels_) fds.push_back({ch.listen, POLLIN, 0});
    if (!stalled) {
      for (auto& c : control_clients_) fds.push_back({c->fd, POLLIN, 0});
    }
    // Report clients only matter for noticing hang-ups; their data is ignored.
    Nanos next_tick = channels_[0].next_tick;
    for (Channel& ch : channels_) {
      next_tick = std::min(next_tick, ch.next_tick);
      for (auto& c : ch.clients) fds.push_back({c->fd, POLLIN, 0});
    }
    const Nanos wait = std::max<Nanos>(0, next_tick - now);
    const int timeout_ms = static_cast<int>(std::min<Nanos>(wait / kNanosPerMilli + 1, 50));
    (void)::poll(fds.data(), fds.size(), stalled ? std::min(timeout_ms, 5) : timeout_ms);

    std::uint64_t drained = 0;
    while (::read(wake_fd_, &drained, sizeof drained) > 0) {
    }
    accept_all(control_listen_, control_clients_);
    for (Channel& ch : channels_) accept_all(ch.listen, ch.clients);
    {
      std::lock_guard lock(mutex_);
      if (!stalled) {
        for (auto& c : control_clients_) serve_control(*c);
      }
      for (Channel& ch : channels_) {
        for (auto& c : ch.clients) {
          std::array<std::uint8_t, 256> sink{};
          std::size_t got = 0;
          const tcp::Io io = tcp::receive(c->fd, sink, got);
          if (io == tcp::Io::Closed || io == tcp::Io::Error) tcp::close_fd(c->fd);
        }
      }
      now = monotonic_now();
      if (now >= next_tick) {
        controller_.advance(static_cast<double>(now - last_advance) * 1e-9);
        last_advance = now;
      }
      for (std::size_t i = 0; i < kChannels; ++i) {
        Channel& ch = channels_[i];
        if (now < ch.next_tick) continue;
        if (!stalled && !reports_paused_) send_reports(i);
        // Whole missed periods are skipped, never sent in a burst.
        ch.next_tick += ch.period * (1 + (now - ch.next_tick) / ch.period);
      }
    }
    std::erase_if(control_clients_, [](const auto& c) { return c->fd < 0; });
    int report_clients = 0;
    for (Channel& ch : channels_) {
      std::erase_if(ch.clients, [](const auto& c) { return c->fd < 0; });
      report_clients += static_cast<int>(ch.clients.size());
    }
    control_count_ = static_cast<int>(control_clients_.size());
    report_count_ = report_clients;
  }
}

}  // namespace ace::xarm
