#include "hal/dynamixel/emulator.hpp"

#include "firmware_like/thread_plan.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <numbers>

#include "hal/dynamixel/packet_builder.hpp"
#include "hal/dynamixel/status_packet.hpp"
#include "hal/dynamixel/stream_parser.hpp"
#include "hal/serial/serial_port.hpp"
#include "hal/serial/termios2_rate.hpp"

namespace ace::dxl {
namespace {

void sleep_us(int us) {
  if (us <= 0) return;
  timespec ts{us / 1'000'000, static_cast<long>(us % 1'000'000) * 1000};
  while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}

std::uint16_t u16(std::span<const std::uint8_t> p, std::size_t at) {
  return static_cast<std::uint16_t>(p[at] | (p[at + 1] << 8));
}

std::int64_t wire_time_ns(std::size_t bytes, std::uint32_t baud) {
  return static_cast<std::int64_t>(bytes * 10ull * 1'000'000'000ull / baud);
}

void sleep_until_ns(std::int64_t t_ns) {
  // A due time already past needs no system call (which can still yield the CPU to others).
  // The last stretch is spun: a timed sleep wakes tens of microseconds late on a loaded host,
  // which at 1 Mbps is several bytes of wire time.
  constexpr std::int64_t kSpinNs = 150'000;
  const std::int64_t sleep_to = t_ns - kSpinNs;
  if (sleep_to > serial::monotonic_ns()) {
    timespec ts{static_cast<time_t>(sleep_to / 1'000'000'000),
                static_cast<long>(sleep_to % 1'000'000'000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
  while (serial::monotonic_ns() < t_ns) {
  }
}

}  // namespace

Emulator::~Emulator() {
  stop();
}

Status Emulator::start(const EmulatorOptions& options) {
  stop();
  options_ = options;
  if (options.servos < 1 || options.first_id + options.servos - 1 > kMaxServoId) {
    return Status::error("emulator: servo IDs must lie in 0..252");
  }
  const int baud_reg = xl330::register_from_baud(options.baud);
  if (baud_reg < 0) {
    return Status::error("emulator: an XL330 cannot run at " + std::to_string(options.baud) +
                         " bps (57600, 115200, 1000000, 2000000, 3000000, 4000000 or 9600)");
  }
  servos_.clear();
  for (int i = 0; i < options.servos; ++i) {
    servos_.emplace_back(static_cast<std::uint8_t>(options.first_id + i), options.firmware_version,
                         static_cast<std::uint8_t>(baud_reg), options.return_delay);
  }
  present_.assign(servos_.size(), true);
  angles_.assign(servos_.size(), 0.0);
  held_.assign(servos_.size(), false);
  held_ticks_.assign(servos_.size(), 0);
  previous_angles_.assign(servos_.size(), 0.0);
  if (Status s = open_line(); !s) return s;
  wake_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) return Status::error(std::string("eventfd: ") + std::strerror(errno));
  start_ns_ = serial::monotonic_ns();
  previous_sample_ns_ = start_ns_;
  update_sensors();
  running_ = true;
  thread_ = std::thread([this] {
    // On the control loop's path in the simulated rig: a late emulator must not look like a
    // failing device.
    (void)rt::apply_thread_class(rt::ThreadClass::kDevice, "dxl_emulator");
    run();
  });
  return Status::ok();
}

void Emulator::stop() {
  if (thread_.joinable()) {
    request(Request::kStop);
    thread_.join();
  }
  running_ = false;
  close_line();
  if (wake_fd_ >= 0) ::close(wake_fd_);
  wake_fd_ = -1;
}

Status Emulator::open_line() {
  if (options_.tty.empty()) {
    if (Status s = pty_.open(); !s) return std::move(s).context("emulator");
    line_fd_ = pty_.fd();
    path_ = pty_.slave_path();
    return Status::ok();
  }
  const int fd = ::open(options_.tty.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    return Status::error("emulator: cannot open " + options_.tty + ": " + std::strerror(errno));
  }
  termios t{};
  tcgetattr(fd, &t);
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  tcsetattr(fd, TCSANOW, &t);
  line_fd_ = fd;
  path_ = options_.tty;
  return Status::ok();
}

void Emulator::close_line() {
  if (options_.tty.empty()) {
    pty_.close();
  } else if (line_fd_ >= 0) {
    ::close(line_fd_);
  }
  line_fd_ = -1;
}

std::string Emulator::path() const {
  std::lock_guard lock(mutex_);
  return path_;
}

void Emulator::request(Request r) {
  std::unique_lock lock(mutex_);
  if (!running_) {
    lock.unlock();
    perform(r);
    return;
  }
  pending_ = r;
  const std::uint64_t one = 1;
  (void)!::write(wake_fd_, &one, sizeof one);
  done_cv_.wait(lock, [&] { return pending_ == Request::kNone; });
}

// Runs on the emulator thread (or the caller's when the thread is not running).
void Emulator::perform(Request r) {
  switch (r) {
    case Request::kUnplug:
      close_line();
      break;
    case Request::kReplug:
      if (line_fd_ < 0) (void)open_line();
      break;
    case Request::kStop:
    case Request::kNone:
      break;
  }
}

void Emulator::unplug() {
  request(Request::kUnplug);
}

std::string Emulator::replug() {
  request(Request::kReplug);
  return path();
}

void Emulator::drop_replies(int count) {
  std::lock_guard lock(mutex_);
  drop_ = count;
}
void Emulator::corrupt_crc(int count) {
  std::lock_guard lock(mutex_);
  corrupt_ = count;
}
void Emulator::truncate_replies(int count, int keep_bytes) {
  std::lock_guard lock(mutex_);
  truncate_ = count;
  truncate_keep_ = keep_bytes;
}
void Emulator::inject_noise(std::vector<std::uint8_t> bytes) {
  std::lock_guard lock(mutex_);
  noise_ = std::move(bytes);
}
void Emulator::set_extra_delay_us(int us) {
  std::lock_guard lock(mutex_);
  extra_delay_us_ = us;
}
void Emulator::set_periodic_faults(const Periodic& p) {
  std::lock_guard lock(mutex_);
  periodic_ = p;
}
void Emulator::set_servo_present(std::uint8_t id, bool present) {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < servos_.size(); ++i) {
    if (servos_[i].id() == id) present_[i] = present;
  }
}
void Emulator::hold_present_position(std::uint8_t id, std::int32_t ticks) {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < servos_.size(); ++i) {
    if (servos_[i].id() != id) continue;
    held_[i] = true;
    held_ticks_[i] = ticks;
  }
}
void Emulator::set_hardware_error(std::uint8_t id, std::uint8_t bits) {
  std::lock_guard lock(mutex_);
  for (auto& s : servos_) {
    if (s.id() == id) s.set_hardware_error(bits);
  }
}
void Emulator::set_fast_sync_supported(bool supported) {
  std::lock_guard lock(mutex_);
  options_.fast_sync_supported = supported;
}
void Emulator::poke(std::uint8_t id, std::uint16_t address, std::uint8_t value) {
  std::lock_guard lock(mutex_);
  for (auto& s : servos_) {
    if (s.id() == id) s.poke(address, value);
  }
}
std::uint64_t Emulator::requests_seen() const {
  std::lock_guard lock(mutex_);
  return requests_;
}
std::int64_t Emulator::last_reply_after_ns() const {
  std::lock_guard lock(mutex_);
  return last_reply_after_ns_;
}
std::uint64_t Emulator::crc_errors_seen() const {
  std::lock_guard lock(mutex_);
  return crc_errors_;
}

void Emulator::update_sensors() {
  const std::int64_t now = serial::monotonic_ns();
  const double t = static_cast<double>(now - start_ns_) * 1e-9;
  if (options_.motion) {
    options_.motion(t, angles_);
  } else {
    std::fill(angles_.begin(), angles_.end(), 0.0);
  }
  const double dt = static_cast<double>(now - previous_sample_ns_) * 1e-9;
  constexpr double kTicksPerRad = xl330::kTicksPerTurn / (2.0 * std::numbers::pi);
  for (std::size_t i = 0; i < servos_.size(); ++i) {
    const std::int32_t zero = i < options_.zero_ticks.size() ? options_.zero_ticks[i] : 0;
    const auto position = static_cast<std::int32_t>(zero + std::llround(angles_[i] * kTicksPerRad));
    // Present Velocity unit: 0.229 rpm.
    const double rpm =
        dt > 0 ? (angles_[i] - previous_angles_[i]) / dt * 60.0 / (2.0 * std::numbers::pi) : 0.0;
    servos_[i].set_realtime_tick(static_cast<std::uint16_t>((now - start_ns_) / 1'000'000 % 32768));
    // With torque on in a position mode the servo drives itself toward Goal Position.
    if (servos_[i].track(dt)) continue;
    if (held_[i]) {
      servos_[i].set_present(held_ticks_[i], 0);
      continue;
    }
    servos_[i].set_present(position, static_cast<std::int32_t>(std::lround(rpm / 0.229)));
  }
  previous_angles_ = angles_;
  previous_sample_ns_ = now;
}

EmulatedServo* Emulator::reachable(std::uint8_t id) {
  for (std::size_t i = 0; i < servos_.size(); ++i) {
    if (servos_[i].id() != id || !present_[i]) continue;
    // A servo decodes only what arrives at its own rate; at any other rate the request is noise.
    if (xl330::baud_from_register(servos_[i].baud_register()) != line_baud_) return nullptr;
    return &servos_[i];
  }
  return nullptr;
}

std::uint32_t Emulator::host_baud() const {
  // On a pty the client's rate is the slave's termios, which the master's ioctl reports.
  if (options_.tty.empty() && line_fd_ >= 0) {
    std::uint32_t b = 0;
    if (serial::get_rate_termios2(line_fd_, b) == 0 && b > 0) return b;
  }
  return options_.baud;
}

void Emulator::reply(EmulatedServo& s, std::uint8_t id, std::uint8_t error,
                     std::span<const std::uint8_t> data, std::vector<Outgoing>& out) {
  std::array<std::uint8_t, kMaxPacketSize> buf{};
  const Built b = build_status(buf, id, static_cast<std::uint8_t>(error | s.alert_bits()), data);
  if (!b.ok()) return;
  Outgoing o;
  o.bytes.assign(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(b.length));
  o.delay_us = static_cast<int>(s.return_delay()) * static_cast<int>(xl330::kReturnDelayUnitUs);
  out.push_back(std::move(o));
}

void Emulator::handle_bad_crc(std::uint8_t id, std::vector<Outgoing>& out) {
  ++crc_errors_;
  if (EmulatedServo* s = reachable(id); s != nullptr && s->status_return_level() >= 1) {
    reply(*s, s->id(), static_cast<std::uint8_t>(DeviceError::kCrcError), {}, out);
  }
}

void Emulator::fast_read(std::span<const FastRead> reads, std::vector<Outgoing>& out) {
  // The first servo of the list sends the header with the length of the whole reply, then each
  // servo appends its block when the one before it has finished. A servo that is absent (or
  // silenced by Status Return Level 0) breaks the chain: nothing follows its predecessor.
  std::vector<std::vector<std::uint8_t>> store(reads.size());
  std::vector<FastSyncBlock> blocks(reads.size());
  std::vector<std::size_t> lengths(reads.size());
  std::size_t answering = reads.size();
  int delay = 0;
  for (std::size_t i = 0; i < reads.size(); ++i) {
    store[i].assign(reads[i].length, 0);
    lengths[i] = reads[i].length;
    blocks[i] = FastSyncBlock{reads[i].id, 0, store[i]};
    EmulatedServo* s = answering == reads.size() ? reachable(reads[i].id) : nullptr;
    if (s == nullptr || s->status_return_level() < 1) {
      answering = std::min(answering, i);
      continue;
    }
    const DeviceError e = s->read(reads[i].address, reads[i].length, store[i]);
    blocks[i].error = static_cast<std::uint8_t>(static_cast<std::uint8_t>(e) | s->alert_bits());
    if (i == 0) delay = s->return_delay() * static_cast<int>(xl330::kReturnDelayUnitUs);
  }
  if (answering == 0) return;
  std::array<std::uint8_t, kMaxPacketSize> buf{};
  const Built b = build_fast_status(buf, blocks);
  if (!b.ok()) return;
  const std::size_t end =
      answering == reads.size() ? b.length : fast_status_block_end(lengths, answering);
  Outgoing o;
  o.bytes.assign(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(end));
  o.delay_us = delay;
  out.push_back(std::move(o));
}

void Emulator::handle_frame(const Frame& f, std::vector<Outgoing>& out) {
  ++requests_;
  line_baud_ = host_baud();
  update_sensors();
  const auto p = f.params;
  std::array<std::uint8_t, kMaxLengthField> data{};
  const auto ins = static_cast<Instruction>(f.instruction);
  const bool broadcast = f.id == kBroadcastId;
  // The reply follows the Status Return Level and the ID in force when the instruction arrived:
  // a write that changes either is still answered, from the old ID, as the SDK expects.
  auto answer = [&](EmulatedServo& s, std::uint8_t level, std::uint8_t id, DeviceError e) {
    if (level >= 2) reply(s, id, static_cast<std::uint8_t>(e), {}, out);
  };
  // Unicast instructions that change state: run `act` on the addressed servo and answer.
  auto unicast = [&](auto&& act) {
    EmulatedServo* s = reachable(f.id);
    if (s == nullptr) return;
    const std::uint8_t level = s->status_return_level();
    const std::uint8_t id = s->id();
    answer(*s, level, id, act(*s));
  };
  // Broadcast variants: every reachable servo acts, none answers.
  auto every = [&](auto&& act) {
    for (auto& s : servos_) {
      if (reachable(s.id()) == &s) (void)act(s);
    }
  };

  switch (ins) {
    case Instruction::kPing: {
      for (auto& s : servos_) {
        if (!broadcast && s.id() != f.id) continue;
        EmulatedServo* r = reachable(s.id());
        if (r != &s) continue;
        std::array<std::uint8_t, 8> table{};
        (void)r->read(xl330::kModelNumber, 2, table);
        (void)r->read(xl330::kFirmwareVersion, 1, std::span(table).subspan(2));
        const std::uint8_t d[3] = {table[0], table[1], table[2]};
        reply(*r, r->id(), 0, d, out);
      }
      return;
    }
    case Instruction::kRead: {
      EmulatedServo* s = broadcast ? nullptr : reachable(f.id);
      if (s == nullptr || s->status_return_level() < 1) return;
      if (p.size() != 4) return reply(*s, s->id(), 5, {}, out);
      const std::uint16_t len = u16(p, 2);
      const DeviceError e = s->read(u16(p, 0), len, data);
      if (e != DeviceError::kNone) return reply(*s, s->id(), static_cast<std::uint8_t>(e), {}, out);
      return reply(*s, s->id(), 0, std::span<const std::uint8_t>(data.data(), len), out);
    }
    case Instruction::kWrite:
    case Instruction::kRegWrite: {
      const bool reg = ins == Instruction::kRegWrite;
      auto act = [&](EmulatedServo& s) {
        if (p.size() < 3) return DeviceError::kDataLengthError;
        return reg ? s.reg_write(u16(p, 0), p.subspan(2)) : s.write(u16(p, 0), p.subspan(2));
      };
      return broadcast ? every(act) : unicast(act);
    }
    case Instruction::kAction: {
      auto act = [](EmulatedServo& s) { return s.action(); };
      return broadcast ? every(act) : unicast(act);
    }
    case Instruction::kFactoryReset: {
      if (broadcast) return;  // not emulated for the broadcast ID (docs/exoskeleton.md)
      return unicast([&](EmulatedServo& s) {
        return p.size() == 1 ? s.factory_reset(p[0]) : DeviceError::kDataLengthError;
      });
    }
    case Instruction::kReboot: {
      if (broadcast) return;
      return unicast([](EmulatedServo& s) {
        s.reboot();
        return DeviceError::kNone;
      });
    }
    case Instruction::kClear: {
      auto act = [&](EmulatedServo& s) {
        constexpr std::uint8_t kKey[5] = {0x01, 0x44, 0x58, 0x4C, 0x22};
        if (p.size() != 5) return DeviceError::kDataLengthError;
        if (!std::equal(p.begin(), p.end(), kKey)) return DeviceError::kDataRangeError;
        return s.clear_multi_turn();
      };
      return broadcast ? every(act) : unicast(act);
    }
    case Instruction::kSyncRead: {
      if (!broadcast || p.size() < 5) return;
      const std::uint16_t addr = u16(p, 0);
      const std::uint16_t len = u16(p, 2);
      for (std::uint8_t id : p.subspan(4)) {
        EmulatedServo* s = reachable(id);
        if (s == nullptr || s->status_return_level() < 1) continue;
        const DeviceError e = s->read(addr, len, data);
        if (e != DeviceError::kNone) {
          reply(*s, s->id(), static_cast<std::uint8_t>(e), {}, out);
        } else {
          reply(*s, s->id(), 0, std::span<const std::uint8_t>(data.data(), len), out);
        }
      }
      return;
    }
    case Instruction::kFastSyncRead:
    case Instruction::kFastBulkRead: {
      if (!broadcast || !options_.fast_sync_supported) return;
      std::vector<FastRead> reads;
      if (ins == Instruction::kFastSyncRead) {
        if (p.size() < 5) return;
        for (std::uint8_t id : p.subspan(4)) reads.push_back({id, u16(p, 0), u16(p, 2)});
      } else {
        if (p.empty() || p.size() % 5 != 0) return;
        for (std::size_t at = 0; at < p.size(); at += 5) {
          reads.push_back({p[at], u16(p, at + 1), u16(p, at + 3)});
        }
      }
      for (const FastRead& r : reads) {
        if (r.length == 0 || r.length > kMaxLengthField) return;
      }
      return fast_read(reads, out);
    }
    case Instruction::kSyncWrite: {
      if (!broadcast || p.size() < 4) return;
      const std::uint16_t addr = u16(p, 0);
      const std::uint16_t len = u16(p, 2);
      if (len == 0) return;
      for (std::size_t at = 4; at + 1 + len <= p.size(); at += 1u + len) {
        if (EmulatedServo* s = reachable(p[at]); s != nullptr) {
          (void)s->write(addr, p.subspan(at + 1, len));
        }
      }
      return;
    }
    case Instruction::kBulkWrite: {
      if (!broadcast) return;
      for (std::size_t at = 0; at + 5 <= p.size();) {
        const std::uint16_t len = u16(p, at + 3);
        if (len == 0 || at + 5 + len > p.size()) return;
        if (EmulatedServo* s = reachable(p[at]); s != nullptr) {
          (void)s->write(u16(p, at + 1), p.subspan(at + 5, len));
        }
        at += 5u + len;
      }
      return;
    }
    case Instruction::kBulkRead: {
      if (!broadcast || p.size() % 5 != 0) return;
      for (std::size_t at = 0; at + 5 <= p.size(); at += 5) {
        EmulatedServo* s = reachable(p[at]);
        if (s == nullptr || s->status_return_level() < 1) continue;
        const std::uint16_t len = u16(p, at + 3);
        const DeviceError e = s->read(u16(p, at + 1), len, data);
        if (e != DeviceError::kNone) {
          reply(*s, s->id(), static_cast<std::uint8_t>(e), {}, out);
        } else {
          reply(*s, s->id(), 0, std::span<const std::uint8_t>(data.data(), len), out);
        }
      }
      return;
    }
    default: {
      EmulatedServo* s = broadcast ? nullptr : reachable(f.id);
      if (s != nullptr)
        answer(*s, s->status_return_level(), s->id(), DeviceError::kInstructionError);
      return;
    }
  }
}

// Called without the lock: sleeps and writes, consulting the fault counters per packet. Every
// reply is due at an absolute time: the request's end on the wire (its own wire time after it
// arrived, with --pace), then each reply's Return Delay Time and, with --pace, its wire time.
void Emulator::send(std::vector<Outgoing>& out, std::int64_t arrived_ns, std::size_t request_bytes,
                    std::uint32_t baud) {
  std::int64_t due_ns = arrived_ns;
  if (options_.pace_wire && !out.empty()) due_ns += wire_time_ns(request_bytes, baud);
  for (Outgoing& o : out) {
    std::vector<std::uint8_t> noise;
    int extra = 0;
    bool drop = false;
    {
      std::lock_guard lock(mutex_);
      extra = extra_delay_us_;
      noise.swap(noise_);
      const std::uint64_t k = ++replies_sent_;
      auto due = [k](int every) { return every > 0 && k % static_cast<std::uint64_t>(every) == 0; };
      if (due(periodic_.drop_every)) ++drop_;
      if (due(periodic_.corrupt_every)) ++corrupt_;
      if (due(periodic_.truncate_every)) {
        ++truncate_;
        truncate_keep_ = static_cast<int>(o.bytes.size() / 2);
      }
      if (due(periodic_.noise_every)) noise = {0xFF, 0xFF, 0xFD, 0x00, 0x5A, 0xFF};
      if (drop_ > 0) {
        --drop_;
        drop = true;
      } else if (corrupt_ > 0) {
        --corrupt_;
        o.bytes.back() ^= 0x5A;
      } else if (truncate_ > 0) {
        --truncate_;
        o.bytes.resize(
            std::min<std::size_t>(o.bytes.size(), static_cast<std::size_t>(truncate_keep_)));
      }
    }
    due_ns += std::int64_t{o.delay_us + extra} * 1000;
    if (options_.pace_wire) due_ns += wire_time_ns(o.bytes.size(), baud);
    sleep_until_ns(due_ns);
    if (line_fd_ < 0) return;
    if (!noise.empty()) (void)!::write(line_fd_, noise.data(), noise.size());
    if (drop) continue;
    std::size_t done = 0;
    // Wire time as modelled, measured on the emulator's side: request arrival to reply written.
    const auto measure = [&] {
      std::lock_guard lock(mutex_);
      last_reply_after_ns_ = serial::monotonic_ns() - arrived_ns;
    };
    struct AtEnd {
      decltype(measure)& f;
      ~AtEnd() { f(); }
    } at_end{measure};
    while (done < o.bytes.size()) {
      const ssize_t n = ::write(line_fd_, o.bytes.data() + done, o.bytes.size() - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
      } else if (n < 0 && errno == EAGAIN) {
        pollfd pw{line_fd_, POLLOUT, 0};
        ::poll(&pw, 1, 10);
      } else {
        break;
      }
    }
  }
}

void Emulator::run() {
  StreamParser parser(StreamParser::Accept::kInstructionsOnly);
  std::array<std::uint8_t, 512> buf{};
  std::vector<Outgoing> out;
  for (;;) {
    int fd = -1;
    {
      std::unique_lock lock(mutex_);
      if (pending_ != Request::kNone) {
        const Request r = pending_;
        perform(r);
        parser.reset();
        pending_ = Request::kNone;
        done_cv_.notify_all();
        if (r == Request::kStop) {
          running_ = false;
          return;
        }
      }
      fd = line_fd_;
    }
    pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {fd, POLLIN, 0}};
    const int r = ::poll(fds, fd >= 0 ? 2 : 1, 50);
    if (r <= 0) continue;
    if (fds[0].revents & POLLIN) {
      std::uint64_t v;
      (void)!::read(wake_fd_, &v, sizeof v);
    }
    if (fd < 0 || !(fds[1].revents & POLLIN)) {
      if (fd >= 0 && (fds[1].revents & (POLLHUP | POLLERR))) sleep_us(1000);
      continue;
    }
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n <= 0) continue;
    const std::int64_t arrived_ns = serial::monotonic_ns();
    std::span<const std::uint8_t> rest(buf.data(), static_cast<std::size_t>(n));
    while (!rest.empty()) {
      rest = rest.subspan(parser.feed(rest));
      Frame f;
      for (ParseEvent e; (e = parser.next(f)) != ParseEvent::kNeedMore;) {
        out.clear();
        std::size_t request_bytes = 0;
        std::uint32_t baud = 0;
        {
          std::lock_guard lock(mutex_);
          if (e == ParseEvent::kFrame) {
            handle_frame(f, out);
            request_bytes = f.wire.size();
          }
          if (e == ParseEvent::kBadCrc) {
            line_baud_ = host_baud();
            handle_bad_crc(parser.last_rejected_id(), out);
          }
          baud = line_baud_;
        }
        send(out, arrived_ns, request_bytes, baud);
      }
    }
  }
}

}  // namespace ace::dxl
