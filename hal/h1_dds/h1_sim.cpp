#include "hal/h1_dds/h1_sim.hpp"

#include <algorithm>
#include <cmath>

#include "hal/h1_dds/message_crc.hpp"

namespace ace::h1dds {

namespace {
struct JointModel {
  double lower, upper, torque;
};
// unitree_mujoco h1.xml ranges [rad] and ctrlrange torque limits [N m]; slot 9 is not a joint.
constexpr JointModel kJoints[20] = {
    {-0.43, 0.43, 200}, {-3.14, 2.53, 200}, {-0.26, 2.05, 300}, {-0.43, 0.43, 200},
    {-3.14, 2.53, 200}, {-0.26, 2.05, 300}, {-2.35, 2.35, 200}, {-0.43, 0.43, 200},
    {-0.43, 0.43, 200}, {0.0, 0.0, 0},      {-0.87, 0.52, 40},  {-0.87, 0.52, 40},
    {-2.87, 2.87, 40},  {-3.11, 0.34, 40},  {-4.45, 1.3, 18},   {-1.25, 2.61, 18},
    {-2.87, 2.87, 40},  {-0.34, 3.11, 40},  {-1.3, 4.45, 18},   {-1.25, 2.61, 18}};
constexpr int kWeightSlot = 9;
constexpr double kFingerSpeed = 2.0;  // [1/s] of the 0..1 range
constexpr Nanos kHandCommandTimeout = kNanosPerSecond;
constexpr Nanos kHandStatePeriod = 10 * kNanosPerMilli;
}  // namespace

Status H1Sim::open(const H1SimConfig& config) {
  close();
  config_ = config;
  if (Status s = participant_.open(config.participant); !s) return std::move(s).context("h1 sim");
  dds::Qos rq = dds::kReaderDefaults;
  rq.depth = static_cast<int>(batch_.size());  // every sample counts for the CRC check
  for (Status s : {arm_sdk_reader_.open(participant_, "rt/arm_sdk", dds::TypeId::GoLowCmd, rq,
                                        static_cast<int>(batch_.size())),
                   lowcmd_reader_.open(participant_, "rt/lowcmd", dds::TypeId::GoLowCmd, rq,
                                       static_cast<int>(batch_.size())),
                   state_writer_.open(participant_, "rt/lowstate", dds::TypeId::GoLowState,
                                      dds::kWriterDefaults)}) {
    if (!s) return std::move(s).context("h1 sim");
  }
  if (config.hands) {
    for (Status s : {hand_reader_.open(participant_, "rt/inspire/cmd", dds::TypeId::GoMotorCmds,
                                       dds::kReaderDefaults),
                     hand_writer_.open(participant_, "rt/inspire/state", dds::TypeId::GoMotorStates,
                                       dds::kWriterDefaults),
                     hand_cmd_.allocate(dds::TypeId::GoMotorCmds, 32),
                     hand_state_.allocate(dds::TypeId::GoMotorStates, 12)}) {
      if (!s) return std::move(s).context("h1 sim hands");
    }
    hand_state_.as<dds::go::MotorStates>().states.length = 12;
  }
  q_ = pose_;
  dq_ = {};
  tau_ = {};
  hand_.fill(1.0);  // open
  hand_target_ = hand_;
  dds::clear(state_);
  dds::clear(arm_sdk_);
  dds::clear(lowcmd_);
  state_.head[0] = 0xFE;
  state_.head[1] = 0xEF;
  state_.level_flag = 0xFF;
  state_.imu_state.quaternion[0] = 1.0f;
  started_ = now_ = next_state_ = next_hand_state_ = 0;
  have_arm_sdk_ = have_lowcmd_ = false;
  weight_ = 0.0;
  counters_ = {};
  open_ = true;
  return Status::ok();
}

void H1Sim::close() noexcept {
  arm_sdk_reader_.close();
  lowcmd_reader_.close();
  state_writer_.close();
  hand_reader_.close();
  hand_writer_.close();
  hand_cmd_.reset();
  hand_state_.reset();
  participant_.close();
  open_ = false;
}

void H1Sim::set_pose(int slot, double q) noexcept {
  const auto i = static_cast<std::size_t>(slot);
  pose_[i] = q;
  q_[i] = q;
  dq_[i] = 0.0;
}

void H1Sim::take_commands(Nanos now) noexcept {
  auto drain = [&](dds::Reader& reader, dds::go::LowCmd& latest, bool& have, std::uint64_t& count) {
    const int n = reader.take(batch_.data(), now);
    for (int i = 0; i < n; ++i) {
      ++count;
      if (!crc_ok(batch_[static_cast<std::size_t>(i)])) {
        ++counters_.bad_crc;
        if (!config_.accept_bad_crc) {
          ++counters_.rejected;
          continue;
        }
      }
      latest = batch_[static_cast<std::size_t>(i)];
      have = true;
    }
  };
  drain(arm_sdk_reader_, arm_sdk_, have_arm_sdk_, counters_.arm_sdk);
  if (config_.accept_lowcmd) drain(lowcmd_reader_, lowcmd_, have_lowcmd_, counters_.lowcmd);
  // Like the public simulator, the last command keeps applying (no timeout is documented).
  weight_ = have_arm_sdk_ ? std::clamp<double>(arm_sdk_.motor_cmd[kWeightSlot].q, 0.0, 1.0) : 0.0;
}

void H1Sim::integrate(double dt) noexcept {
  for (std::size_t i = 0; i < 20; ++i) {
    if (static_cast<int>(i) == kWeightSlot) continue;
    const JointModel& j = kJoints[i];
    auto pd = [&](const dds::go::MotorCmd& m) {
      return m.kp * (m.q - q_[i]) + m.kd * (m.dq - dq_[i]) + m.tau;
    };
    // The robot's own controller, or the debug-mode command that replaced it.
    double tau = have_lowcmd_ ? pd(lowcmd_.motor_cmd[i])
                              : config_.own_kp * (pose_[i] - q_[i]) - config_.own_kd * dq_[i];
    if (have_arm_sdk_ && !have_lowcmd_) {
      const dds::go::MotorCmd& m = arm_sdk_.motor_cmd[i];
      if (m.kp != 0.0f || m.kd != 0.0f || m.tau != 0.0f) {
        tau = (1.0 - weight_) * tau + weight_ * pd(m);
      }
    }
    tau = std::clamp(tau, -j.torque, j.torque);
    tau_[i] = tau;
    dq_[i] += dt * (tau - config_.friction * dq_[i]) / config_.inertia;
    q_[i] += dt * dq_[i];
    if (q_[i] < j.lower || q_[i] > j.upper) {
      q_[i] = std::clamp(q_[i], j.lower, j.upper);
      dq_[i] = 0.0;
    }
  }
}

void H1Sim::publish_state(Nanos now) noexcept {
  if (silent_.load(std::memory_order_relaxed)) return;
  if (!stale_.load(std::memory_order_relaxed)) {
    for (std::size_t i = 0; i < 20; ++i) {
      dds::go::MotorState& m = state_.motor_state[i];
      m.mode = static_cast<int>(i) == kWeightSlot ? 0 : 0x01;
      m.q = m.q_raw = static_cast<float>(q_[i]);
      m.dq = m.dq_raw = static_cast<float>(dq_[i]);
      m.tau_est = static_cast<float>(tau_[i]);
      m.temperature = 30;
    }
    state_.tick = static_cast<std::uint32_t>((now - started_) / kNanosPerMilli);
    state_.power_v = 60.0f;
  }
  seal(state_);
  if (bad_crc_.load(std::memory_order_relaxed)) state_.crc ^= 0x1u;
  if (state_writer_.write(&state_)) ++counters_.states;
}

void H1Sim::serve_hands(Nanos now, double dt) noexcept {
  auto& cmd = hand_cmd_.as<dds::go::MotorCmds>();
  if (hand_reader_.take(&cmd, now) > 0) {
    ++counters_.hand_cmds;
    if (cmd.cmds.length < 12) {
      ++counters_.short_hand_cmds;
    } else {
      for (std::size_t i = 0; i < 12; ++i) {
        // The service: q * 1000 truncated to int16 and clamped to 0..1000.
        const double raw = std::clamp(std::trunc(cmd.cmds.buffer[i].q * 1000.0), 0.0, 1000.0);
        hand_target_[i] = raw / 1000.0;
      }
      last_hand_cmd_ = now;
    }
  }
  // 1 s after the last command the service stops writing; the hand holds where it is.
  const bool writing = last_hand_cmd_ != 0 && now - last_hand_cmd_ <= kHandCommandTimeout;
  for (std::size_t i = 0; i < 12; ++i) {
    if (!writing) hand_target_[i] = hand_[i];
    const double step = kFingerSpeed * dt;
    hand_[i] += std::clamp(hand_target_[i] - hand_[i], -step, step);
  }
  if (now >= next_hand_state_ && !silent_.load(std::memory_order_relaxed)) {
    next_hand_state_ = now + kHandStatePeriod;
    auto& st = hand_state_.as<dds::go::MotorStates>();
    st.states.length = 12;
    for (std::size_t i = 0; i < 12; ++i) {
      st.states.buffer[i] = {};
      // The service reports raw / 1000 of integer angles.
      st.states.buffer[i].q = static_cast<float>(std::round(hand_[i] * 1000.0) / 1000.0);
    }
    (void)hand_writer_.write(&st);
  }
}

void H1Sim::step(Nanos now) noexcept {
  if (!open_) return;
  if (started_ == 0) {
    started_ = now_ = next_state_ = next_hand_state_ = now;
  }
  take_commands(now);
  const double elapsed = static_cast<double>(now - now_) * 1e-9;
  const Nanos state_period = static_cast<Nanos>(1e9 / config_.state_rate_hz);
  while (now_ < now) {
    const Nanos step = std::min<Nanos>(kNanosPerMilli, now - now_);
    integrate(static_cast<double>(step) * 1e-9);
    now_ += step;
  }
  if (now >= next_state_) {
    publish_state(now);
    next_state_ += state_period;
    if (next_state_ <= now) next_state_ = now + state_period;
  }
  if (config_.hands) serve_hands(now, elapsed);
}

}  // namespace ace::h1dds
