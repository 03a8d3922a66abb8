#include "hal/h1_dds/h1_dds_link.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hal/h1_dds/message_crc.hpp"

namespace ace::h1dds {

namespace {
// Weight-0 commands after a ramp down, so that the robot's last arm_sdk sample says "released".
constexpr int kZeroTail = 20;
constexpr std::uint32_t kHandCapacity = 32;

bool is_weak(const H1DdsConfig& c, int slot) {
  return std::find(c.weak_slots.begin(), c.weak_slots.end(), slot) != c.weak_slots.end();
}
}  // namespace

Status H1DdsLink::open() {
  if (open_) return Status::ok();
  if (Status s = config_.validate(); !s) return s;
  if (!dds::available()) {
    return Status::error(
        "h1_dds: this build of ace has no Cyclone DDS (cyclonedds-dev); the h1_dds backend "
        "needs it");
  }
  if (Status s = participant_.open(config_.participant); !s) return std::move(s).context("h1_dds");
  const bool go = config_.family == Family::Go;
  const dds::TypeId cmd_type = go ? dds::TypeId::GoLowCmd : dds::TypeId::HgLowCmd;
  const dds::TypeId state_type = go ? dds::TypeId::GoLowState : dds::TypeId::HgLowState;
  // Unitree keeps Cyclone's defaults; a short blocking time keeps the writer thread on time
  // when a reliable reader stalls.
  dds::Qos wq = dds::kWriterDefaults;
  wq.max_blocking = 2 * kNanosPerMilli;
  const void* any_cmd = go ? static_cast<const void*>(&go_cmd_) : &hg_cmd_;
  if (Status s =
          command_writer_.open(participant_, config_.command_topic.c_str(), cmd_type, wq, any_cmd);
      !s)
    return std::move(s).context("h1_dds");
  if (Status s = state_reader_.open(participant_, config_.state_topic.c_str(), state_type,
                                    dds::kReaderDefaults);
      !s)
    return std::move(s).context("h1_dds");
  if (config_.hands) {
    // The command sample exists (12 entries) before its writer, which preallocates from it.
    for (Status s : {hand_cmd_sample_.allocate(dds::TypeId::GoMotorCmds, kHandEntries),
                     hand_state_sample_.allocate(dds::TypeId::GoMotorStates, kHandCapacity)}) {
      if (!s) return std::move(s).context("h1_dds hands");
    }
    hand_cmd_sample_.as<dds::go::MotorCmds>().cmds.length = kHandEntries;
    for (Status s : {hand_writer_.open(participant_, config_.hand_command_topic.c_str(),
                                       dds::TypeId::GoMotorCmds, wq, hand_cmd_sample_.get()),
                     hand_reader_.open(participant_, config_.hand_state_topic.c_str(),
                                       dds::TypeId::GoMotorStates, dds::kReaderDefaults)}) {
      if (!s) return std::move(s).context("h1_dds hands");
    }
  }
  dds::clear(go_cmd_);
  dds::clear(hg_cmd_);
  dds::clear(go_state_);
  dds::clear(hg_state_);
  go_cmd_.head[0] = 0xFE;
  go_cmd_.head[1] = 0xEF;
  go_cmd_.level_flag = 0xFF;  // LOWLEVEL
  dt_ = 1.0 / config_.publish_rate_hz;
  opened_at_ = monotonic_now();
  have_state_ = have_hand_state_ = holds_latched_ = false;
  weight_ = 0.0;
  zero_tail_ = 0;
  fault_ = H1DdsFault::None;
  fault_now_.store(fault_, std::memory_order_relaxed);
  counters_ = {};
  states_seen_.store(0, std::memory_order_relaxed);
  hands_seen_.store(0, std::memory_order_relaxed);
  published_fault_ = H1DdsFault::None;
  was_active_ = {};
  have_targets_ = {};
  fresh_targets_ = {};
  joined_ = {};
  open_ = true;
  return Status::ok();
}

Status H1DdsLink::start() {
  if (Status s = open(); !s) return s;
  if (!thread_.joinable()) {
    stop_.store(false, std::memory_order_relaxed);
    thread_ = std::thread([this] { run(); });
  }
  // The first state (and the hands'): the safe-enable reference.
  const Nanos end = monotonic_now() + config_.setup_timeout;
  while (true) {
    const bool state_ok = states_seen_.load(std::memory_order_acquire) > 0;
    const bool hands_ok = !config_.hands || hands_seen_.load(std::memory_order_acquire) > 0;
    if (state_ok && hands_ok) break;
    if (monotonic_now() > end) {
      stop();
      if (!state_ok) {
        return Status::error("h1_dds: no " + config_.state_topic + " on domain " +
                             std::to_string(config_.participant.domain) + " within " +
                             std::to_string(config_.setup_timeout / kNanosPerMilli) +
                             " ms (robot off, wrong interface or domain, or a firmware that "
                             "publishes another message family)");
      }
      return Status::error("h1_dds: no " + config_.hand_state_topic +
                           " (is the Inspire hand service running on the robot?)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // The robot's subscribers, within the same bound: a command written before discovery has
  // matched them is dropped unseen, and the robot would not follow while the arms are told to
  // move (a loaded machine once took long enough for the tracking-error rule to stop the arm).
  const auto left = [end] {
    const Nanos now = monotonic_now();
    return end > now ? end - now : Nanos{0};
  };
  if (!command_writer_.wait_matched(1, left())) {
    stop();
    return Status::error(
        "h1_dds: nobody subscribes to " + config_.command_topic + " on domain " +
        std::to_string(config_.participant.domain) + " within " +
        std::to_string(config_.setup_timeout / kNanosPerMilli) +
        " ms (the robot publishes its state but nothing on it listens for commands)");
  }
  if (config_.hands && !hand_writer_.wait_matched(1, left())) {
    stop();
    return Status::error("h1_dds: nobody subscribes to " + config_.hand_command_topic +
                         " (is the Inspire hand service running on the robot?)");
  }
  return Status::ok();
}

void H1DdsLink::run() noexcept {
  MonotonicClock clock;
  const Nanos period = static_cast<Nanos>(1e9 / config_.publish_rate_hz);
  Nanos deadline = clock.now();
  while (!stop_.load(std::memory_order_acquire)) {
    cycle(clock.now());
    states_seen_.store(counters_.states, std::memory_order_release);
    hands_seen_.store(counters_.hand_states, std::memory_order_release);
    deadline += period;
    const Nanos now = clock.now();
    if (deadline < now) deadline = now;
    clock.sleep_until(deadline);
  }
}

void H1DdsLink::stop() noexcept {
  active_[0].store(false, std::memory_order_release);
  active_[1].store(false, std::memory_order_release);
  if (thread_.joinable()) {
    // Hand the arms back gently: the ramp down and its weight-0 tail, bounded.
    const Nanos end = monotonic_now() + static_cast<Nanos>((config_.ramp_down_s + 0.5) * 1e9);
    while (monotonic_now() < end && (weight_now_.load(std::memory_order_relaxed) > 0.0f ||
                                     tail_now_.load(std::memory_order_relaxed) > 0)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    stop_.store(true, std::memory_order_release);
    thread_.join();
  }
  command_writer_.close();
  state_reader_.close();
  hand_writer_.close();
  hand_reader_.close();
  hand_cmd_sample_.reset();
  hand_state_sample_.reset();
  participant_.close();
  open_ = false;
}

void H1DdsLink::raise(H1DdsFault f) noexcept {
  if (fault_ != H1DdsFault::None) return;
  fault_ = f;
  fault_now_.store(f, std::memory_order_relaxed);
}

void H1DdsLink::take_state(Nanos now, bool& fresh) noexcept {
  const bool go = config_.family == Family::Go;
  int n = go ? state_reader_.take(&go_state_, now) : state_reader_.take(&hg_state_, now);
  if (n <= 0) return;
  const bool ok = go ? crc_ok(go_state_) : crc_ok(hg_state_);
  if (!ok) {
    ++counters_.bad_state_crc;
    if (config_.state_crc == StateCrc::Reject) {
      if (++bad_run_ >= config_.bad_state_limit) raise(H1DdsFault::StateCorrupt);
      return;
    }
  }
  bad_run_ = 0;
  const std::size_t slots = config_.slots();
  for (std::size_t i = 0; i < slots; ++i) {
    measured_q_[i] = go ? go_state_.motor_state[i].q : hg_state_.motor_state[i].q;
    measured_dq_[i] = go ? go_state_.motor_state[i].dq : hg_state_.motor_state[i].dq;
  }
  const std::uint32_t tick = go ? go_state_.tick : hg_state_.tick;
  if (!go) mode_machine_ = hg_state_.mode_machine;
  if (!have_state_ || tick != last_tick_) {
    last_tick_ = tick;
    tick_changed_at_ = now;
  }
  have_state_ = true;
  ++counters_.states;
  fresh = true;
}

void H1DdsLink::take_hands(Nanos now, bool& fresh) noexcept {
  if (!config_.hands) return;
  auto& st = hand_state_sample_.as<dds::go::MotorStates>();
  if (hand_reader_.take(&st, now) <= 0) return;
  if (st.states.length < kHandEntries) return;  // the service always sends 12
  for (std::size_t i = 0; i < kHandEntries; ++i) measured_hand_[i] = st.states.buffer[i].q;
  have_hand_state_ = true;
  hand_seen_at_ = now;
  ++counters_.hand_states;
  fresh = true;
}

void H1DdsLink::check_faults(Nanos now) noexcept {
  // Before the first state, set-up's own timeout decides (start()).
  if (have_state_ && state_reader_.silent(now, config_.state_timeout, opened_at_)) {
    raise(H1DdsFault::StateSilent);
  } else if (have_state_ && now - tick_changed_at_ > config_.state_timeout) {
    raise(H1DdsFault::StateStale);
  }
  if (config_.hands && have_hand_state_ &&
      hand_reader_.silent(now, config_.hand_timeout, opened_at_)) {
    raise(H1DdsFault::HandSilent);
  }
}

void H1DdsLink::latch_holds() noexcept {
  // Everything the command carries starts where the robot is.
  cmd_q_ = measured_q_;
  hand_cmd_ = measured_hand_;  // the service takes all 12 entries: a hand not driven holds
  holds_latched_ = true;
}

void H1DdsLink::poll_targets() noexcept {
  for (int side = 0; side < 2; ++side) {
    const bool active = active_[side].load(std::memory_order_acquire);
    if (active != was_active_[side]) {
      have_targets_[side] = false;  // an arm joins (or leaves) with its next command
      fresh_targets_[side] = false;
      joined_[side] = false;
    }
    was_active_[side] = active;
    ArmTargets t;
    if (!targets_[side].read_new(t) || !active) continue;  // an inactive arm holds
    last_targets_[side] = t;
    have_targets_[side] = true;
    fresh_targets_[side] = true;
  }
}

void H1DdsLink::apply_targets() noexcept {
  for (int side = 0; side < 2; ++side) {
    if (!fresh_targets_[side]) continue;
    fresh_targets_[side] = false;
    if (!joined_[side]) {
      // This arm's hand starts at its measured angles (the chain's first target does too).
      for (std::size_t j = 0; j < kHandJoints; ++j) {
        const std::size_t e = hand_entry(side, j);
        hand_cmd_[e] = measured_hand_[e];
      }
      joined_[side] = true;
    }
    const ArmTargets& t = last_targets_[side];
    const auto& joints = config_.arm[side];
    const std::size_t n = std::min<std::size_t>(t.arm_count, joints.size());
    for (std::size_t j = 0; j < n; ++j) {
      cmd_q_[static_cast<std::size_t>(joints[j].slot)] = static_cast<float>(t.arm[j]);
    }
    if (config_.hands) {
      const std::size_t h = std::min<std::size_t>(t.hand_count, kHandJoints);
      for (std::size_t j = 0; j < h; ++j) {
        hand_cmd_[hand_entry(side, j)] =
            static_cast<float>(angle_to_service(t.hand[j], config_.hand_range[j]));
      }
    }
  }
}

void H1DdsLink::publish_command() noexcept {
  const bool go = config_.family == Family::Go;
  const bool debug = config_.command == CommandPath::LowCmdDebug;
  auto put = [&](const JointSlot& j, float q) {
    const auto s = static_cast<std::size_t>(j.slot);
    if (go) {
      dds::go::MotorCmd& m = go_cmd_.motor_cmd[s];
      m.mode = j.mode;
      m.q = q;
      m.dq = m.tau = 0.0f;
      m.kp = j.kp;
      m.kd = j.kd;
    } else {
      dds::hg::MotorCmd& m = hg_cmd_.motor_cmd[s];
      m.mode = j.mode;
      m.q = q;
      m.dq = m.tau = 0.0f;
      m.kp = j.kp;
      m.kd = j.kd;
    }
  };
  if (debug) {
    // Full authority: every joint that no arm drives holds its pose.
    for (int s = 0; s < static_cast<int>(config_.slots()); ++s) {
      JointSlot j = is_weak(config_, s) ? config_.hold_weak : config_.hold_strong;
      j.slot = s;
      put(j, cmd_q_[static_cast<std::size_t>(s)]);
    }
  }
  for (int side = 0; side < 2; ++side) {
    for (const JointSlot& j : config_.arm[side]) put(j, cmd_q_[static_cast<std::size_t>(j.slot)]);
  }
  if (config_.waist.slot >= 0) {
    put(config_.waist, cmd_q_[static_cast<std::size_t>(config_.waist.slot)]);
  }
  if (!debug) {
    const auto w = static_cast<std::size_t>(config_.weight_slot);
    if (go) {
      go_cmd_.motor_cmd[w] = {};
      go_cmd_.motor_cmd[w].q = static_cast<float>(weight_);
    } else {
      hg_cmd_.motor_cmd[w] = {};
      hg_cmd_.motor_cmd[w].q = static_cast<float>(weight_);
    }
  }
  bool ok;
  if (go) {
    seal(go_cmd_);
    ok = command_writer_.write(&go_cmd_);
  } else {
    hg_cmd_.mode_machine = mode_machine_;
    seal(hg_cmd_);
    ok = command_writer_.write(&hg_cmd_);
  }
  if (ok) {
    ++counters_.commands;
  } else {
    ++counters_.refused_writes;
  }
}

void H1DdsLink::publish_hands() noexcept {
  auto& c = hand_cmd_sample_.as<dds::go::MotorCmds>();
  c.cmds.length = kHandEntries;
  for (std::size_t i = 0; i < kHandEntries; ++i) {
    c.cmds.buffer[i] = {};
    c.cmds.buffer[i].q = hand_cmd_[i];
  }
  if (hand_writer_.write(&c)) {
    ++counters_.hand_commands;
  } else {
    ++counters_.refused_writes;
  }
}

void H1DdsLink::cycle(Nanos now) noexcept {
  if (!open_) return;
  ++counters_.cycles;
  bool fresh = false;
  take_state(now, fresh);
  take_hands(now, fresh);
  check_faults(now);
  poll_targets();
  // An arm takes authority with its first command (the chain's safe enable: its measured pose),
  // not at activate(): until then the robot's own controller keeps it.
  const bool commanded = (active_[0].load(std::memory_order_acquire) && have_targets_[0]) ||
                         (active_[1].load(std::memory_order_acquire) && have_targets_[1]);
  const bool want = commanded && fault_ == H1DdsFault::None;
  const bool debug = config_.command == CommandPath::LowCmdDebug;
  if (want && !holds_latched_ && have_state_) latch_holds();
  if (holds_latched_) apply_targets();
  if (!debug) {
    const double before = weight_;
    if (want && holds_latched_) {
      weight_ = std::min(1.0, weight_ + dt_ / config_.ramp_up_s);
    } else {
      weight_ = std::max(0.0, weight_ - dt_ / config_.ramp_down_s);
    }
    if (weight_ > 0.0) zero_tail_ = kZeroTail;
    if (weight_ > 0.0 || before > 0.0 || zero_tail_ > 0) {
      publish_command();
      if (weight_ == 0.0 && zero_tail_ > 0) --zero_tail_;
    }
    if (weight_ == 0.0 && zero_tail_ == 0) holds_latched_ = false;  // the next enable re-latches
  } else if (holds_latched_) {
    publish_command();  // debug mode: holding is the only safe stop
  }
  if (config_.hands && holds_latched_ && have_hand_state_ && (want || weight_ > 0.0)) {
    hand_due_ += dt_ * config_.hand_rate_hz;
    if (hand_due_ >= 1.0) {
      hand_due_ -= 1.0;
      publish_hands();
    }
  }
  weight_now_.store(static_cast<float>(weight_), std::memory_order_relaxed);
  tail_now_.store(zero_tail_, std::memory_order_relaxed);
  if (fresh || fault_ != published_fault_) {
    published_fault_ = fault_;
    LinkSnapshot s;
    s.stamp = now;
    s.sequence = ++sequence_;
    s.tick = last_tick_;
    s.q = measured_q_;
    s.dq = measured_dq_;
    s.hand = measured_hand_;
    s.hand_valid = have_hand_state_;
    s.weight = static_cast<float>(weight_);
    s.fault = fault_;
    snapshots_[0].write(s);
    snapshots_[1].write(s);
  }
}

}  // namespace ace::h1dds
