#include "app/run/exo_stage.hpp"

#include "calib/calibration_file.hpp"
#include "robots/kinematics/model_yaml.hpp"

namespace ace::app {

Status ExoStage::configure() {
  kinematics::ModelSpec spec;
  if (Status s = kinematics::load_model_file(config_.model_file, spec); !s) return s;
  if (Status s = model_.build(spec); !s) return std::move(s).context(config_.model_file);
  if (model_.dof() != static_cast<int>(dxl::kExoJoints)) {
    return Status::error(config_.model_file + ": an exoskeleton arm has 6 joints, the model has " +
                         std::to_string(model_.dof()));
  }
  q_ = kinematics::Model<8>::Config::Zero(model_.dof());
  dxl::ExoBusConfig bus;
  bus.port = config_.port;
  bus.cycle_timeout_ns = config_.cycle_timeout;
  if (!config_.calibration_file.empty()) {
    calib::ArmCalibration c;
    if (Status s = calib::load_calibration(config_.calibration_file, c); !s) return s;
    bus.ids = c.ids;
    bus.joints = c.joints;
    bus.calibrated_pose = c.pose_rad;
  }
  return bus_.configure(bus);
}

void ExoStage::step(const CycleInfo& cycle) noexcept {
  const Nanos t0 = monotonic_now();
  const dxl::CycleResult r = bus_.cycle();
  const dxl::ExoSample& sample = bus_.last_good();
  sim_late_ = config_.simulated && r.fault == dxl::ExoFault::kTimeout;
  bus_fault_ = !r.fresh && !sim_late_;
  const auto bump = [](std::atomic<std::uint64_t>& c) {
    c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  };
  switch (r.fault) {
    case dxl::ExoFault::kNone:
      break;
    case dxl::ExoFault::kCrcError:
      bump(crc_errors_);
      break;
    case dxl::ExoFault::kTimeout:
      bump(sim_late_ ? late_replies_ : timeouts_);
      break;
    case dxl::ExoFault::kServoMissing:
      bump(missing_servo_);
      last_missing_id_.store(r.servo_id, std::memory_order_relaxed);
      break;
    default:
      bump(other_faults_);
      break;
  }
  if (r.fresh && sample.sequence != last_sequence_) {
    last_sequence_ = sample.sequence;
    telemetry_[Latency::exo_read].record(cycle.start, sample.stamp_ns - t0);
    const Nanos f0 = monotonic_now();
    for (std::size_t j = 0; j < dxl::kExoJoints; ++j) q_[static_cast<int>(j)] = sample.q_rad[j];
    if (kinematics::forward_kinematics(model_, data_, q_)) {
      for (int i = 0; i < 3; ++i) {
        wrist_.position[static_cast<std::size_t>(i)] = data_.tip_position[i];
        for (int k = 0; k < 3; ++k) {
          wrist_.rotation[static_cast<std::size_t>(3 * i + k)] = data_.tip_rotation(i, k);
        }
      }
      for (std::size_t j = 0; j < dxl::kExoJoints; ++j) wrist_.joints[j] = sample.q_rad[j];
    }
    telemetry_[Latency::exo_fk].record(cycle.start, monotonic_now() - f0);
  }
  const bool stale =
      sample.sequence == 0 || monotonic_now() - sample.stamp_ns > config_.stale_after;
  if (stale) ++stale_cycles_;
  if (stale && !was_stale_ && sample.sequence != 0) bump(stale_periods_);
  was_stale_ = stale;
  WristMsg msg;
  msg.header = MessageHeader{sample.stamp_ns, sample.sequence};
  msg.payload = wrist_;
  msg.payload.valid = !stale;
  if (!out_.try_push(msg)) faults_.raise(AppFault::RingDrop);
}

}  // namespace ace::app

namespace ace::app {

ExoStage::Counts ExoStage::counts() const noexcept {
  Counts c;
  c.crc_errors = crc_errors_.load(std::memory_order_relaxed);
  c.timeouts = timeouts_.load(std::memory_order_relaxed);
  c.late_replies = late_replies_.load(std::memory_order_relaxed);
  c.missing_servo = missing_servo_.load(std::memory_order_relaxed);
  c.other = other_faults_.load(std::memory_order_relaxed);
  c.stale_periods = stale_periods_.load(std::memory_order_relaxed);
  c.last_missing_id = last_missing_id_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace ace::app
