#pragma once
// The DDS transport: a participant on a configured domain and network interface, and typed
// writers and readers with the QoS the peer expects, on Eclipse Cyclone DDS (C API).
//
// Set-up (open, close, wait_matched) may allocate and block for a bounded time. write() and
// take() are the hot path: they copy to and from samples the caller preallocated and do not
// allocate once the first few samples have warmed Cyclone's internal free lists (the tests in
// test/dds prove it per cycle). They do take Cyclone's short internal locks.
//
// Built without Cyclone DDS (a sysroot that lacks it), every open() fails with a message that
// says so; available() tells beforehand.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"

namespace ace::dds {

// True when this build carries Cyclone DDS.
bool available() noexcept;

// The message types the project registers (hal/dds/idl/*.idl).
enum class TypeId : std::uint8_t {
  GoLowCmd,       // unitree_go::msg::dds_::LowCmd_
  GoLowState,     // unitree_go::msg::dds_::LowState_
  GoMotorCmds,    // unitree_go::msg::dds_::MotorCmds_   (Inspire hand command)
  GoMotorStates,  // unitree_go::msg::dds_::MotorStates_ (Inspire hand state)
  HgLowCmd,       // unitree_hg::msg::dds_::LowCmd_
  HgLowState,     // unitree_hg::msg::dds_::LowState_
  // ROS 2 standard messages (hal/dds/ros2_types.hpp)
  RosBool,             // std_msgs::msg::dds_::Bool_
  RosJointState,       // sensor_msgs::msg::dds_::JointState_
  RosPoseStamped,      // geometry_msgs::msg::dds_::PoseStamped_
  RosPoseArray,        // geometry_msgs::msg::dds_::PoseArray_
  RosTFMessage,        // tf2_msgs::msg::dds_::TFMessage_
  RosDiagnosticArray,  // diagnostic_msgs::msg::dds_::DiagnosticArray_
};
// The registered DDS type name, exactly as peers compare it.
const char* type_name(TypeId type) noexcept;

struct ParticipantConfig {
  int domain = 0;  // 0: the real robot; Unitree's simulator uses 1
  // A network interface name ("eth0", "enp3s0") or address ("192.168.123.99"); empty: Cyclone
  // chooses, or CYCLONEDDS_URI decides when it is set.
  std::string interface;
  // Loopback only: interface lo, no multicast, unicast discovery of 127.0.0.1 (tests and
  // emulators; overrides `interface`).
  bool loopback_only = false;
  // Cyclone XML elements placed inside <Domain> after the project's own (advanced use).
  std::string extra_xml;
  // The participant's USER_DATA QoS (discovery carries it to every peer); "": none.
  std::string user_data;
};

// The Cyclone XML a configuration produces ("" when Cyclone's defaults or CYCLONEDDS_URI apply).
std::string participant_xml(const ParticipantConfig& config);

enum class Reliability : std::uint8_t { BestEffort, Reliable };
enum class Durability : std::uint8_t { Volatile, TransientLocal };

struct Qos {
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  int depth = 1;  // KEEP_LAST depth
  Nanos max_blocking = 100 * kNanosPerMilli;
};
// Cyclone's defaults, which Unitree's SDK keeps on every endpoint: a RELIABLE writer matches
// both kinds of reader and a BEST_EFFORT reader both kinds of writer.
constexpr Qos kWriterDefaults{Reliability::Reliable, Durability::Volatile, 1, 100 * kNanosPerMilli};
constexpr Qos kReaderDefaults{Reliability::BestEffort, Durability::Volatile, 1, 0};

class Participant {
 public:
  Participant() = default;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  ~Participant() { close(); }

  // Creates (or joins, within this process) the domain with the configuration's XML and a
  // participant in it. Two configurations of one domain in one process must agree.
  Status open(const ParticipantConfig& config);
  void close() noexcept;
  bool is_open() const noexcept { return handle_ > 0; }
  std::int32_t handle() const noexcept { return handle_; }
  int domain() const noexcept { return domain_; }

 private:
  std::int32_t handle_ = 0;
  int domain_ = -1;
};

class Writer {
 public:
  Writer() = default;
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer() { close(); }

  // `sample_for_instance`: any sample of the type. With it the writer registers the topic's
  // one (keyless) instance and preallocates serialized samples, which write() reuses: Cyclone
  // 0.10.2 otherwise allocates a fresh one for every sample larger than 256 bytes.
  Status open(Participant& participant, const char* topic, TypeId type, const Qos& qos,
              const void* sample_for_instance = nullptr);
  void close() noexcept;
  bool is_open() const noexcept { return handle_ > 0; }
  // Hot path: publishes one sample of the writer's type. False when Cyclone refused it.
  bool write(const void* sample) noexcept;
  // Readers currently matched (set-up and status use).
  std::uint32_t matched() const noexcept;
  // Set-up: waits up to `timeout` for at least `count` matched readers.
  bool wait_matched(std::uint32_t count, Nanos timeout) const noexcept;
  std::uint64_t written() const noexcept { return written_; }
  std::uint64_t refused() const noexcept { return refused_; }
  // Writes that found no preallocated sample free (Cyclone still held them all) and took
  // Cyclone's allocating path. A reader of the topic in this same process also disables the
  // preallocated path (Cyclone hands it the writer's sample by reference).
  std::uint64_t pool_misses() const noexcept { return pool_misses_; }
  int pool_size() const noexcept { return pool_count_; }

 private:
  Status prime_pool(Participant& participant, const void* sample);
  bool write_pooled(const void* sample) noexcept;

  static constexpr int kPool = 8;
  TypeId type_ = TypeId::GoLowCmd;
  std::int32_t topic_ = 0;
  std::int32_t handle_ = 0;
  void* pool_[kPool] = {};         // ddsi_serdata references this writer owns
  void* local_readers_ = nullptr;  // readers of this topic in this process (std::atomic<int>)
  int pool_count_ = 0;
  int pool_next_ = 0;
  std::uint64_t pool_misses_ = 0;
  std::uint64_t written_ = 0;
  std::uint64_t refused_ = 0;
};

class Reader {
 public:
  Reader() = default;
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() { close(); }

  // `max_batch`: the most samples one take() returns (> 1 only for fixed-size types).
  Status open(Participant& participant, const char* topic, TypeId type, const Qos& qos,
              int max_batch = 1);
  void close() noexcept;
  bool is_open() const noexcept { return handle_ > 0; }
  // Hot path: takes what arrived (at most max_batch samples, oldest first) into the caller's
  // samples `first`, `first + stride`, ... Returns how many valid samples it wrote (0: none),
  // or -1 when Cyclone failed. Samples with sequences must hold a dds-allocated buffer
  // (OwnedSample) so that Cyclone can reuse or grow it.
  int take(void* first, std::size_t stride, Nanos now) noexcept;
  template <class T>
  int take(T* samples, Nanos now) noexcept {
    return take(samples, sizeof(T), now);
  }
  std::uint32_t matched() const noexcept;
  bool wait_matched(std::uint32_t count, Nanos timeout) const noexcept;
  // Blocks until a sample is waiting to be taken or `timeout` passed (true: one is). For far
  // ends and benchmarks that answer each sample at once; never on a control loop, which takes
  // at its own rate.
  bool wait_for_data(Nanos timeout) noexcept;
  // When the last valid sample was taken (0: never), and how many arrived in total.
  Nanos last_sample_at() const noexcept { return last_sample_at_; }
  std::uint64_t samples() const noexcept { return samples_; }
  // The peer is silent: no sample for longer than `timeout` (counted from `since` before the
  // first sample, so a reader that never heard anything also goes silent).
  bool silent(Nanos now, Nanos timeout, Nanos since) const noexcept {
    const Nanos from = last_sample_at_ != 0 ? last_sample_at_ : since;
    return now - from > timeout;
  }

 private:
  std::int32_t topic_ = 0;
  std::int32_t handle_ = 0;
  std::int32_t waitset_ = 0;  // made by the first wait_for_data
  int max_batch_ = 1;
  void* local_readers_ = nullptr;
  std::vector<void*> buffers_;
  std::vector<unsigned char> infos_;  // dds_sample_info_t storage
  Nanos last_sample_at_ = 0;
  std::uint64_t samples_ = 0;
};

// A sample whose memory Cyclone may manage (sequences grow with dds_realloc): allocated with
// Cyclone's allocator at set-up and freed with its type's descriptor.
class OwnedSample {
 public:
  OwnedSample() = default;
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;
  ~OwnedSample() { reset(); }

  // Zeroed storage for one sample of `type`; for the sequence types also a zeroed buffer of
  // `sequence_capacity` elements (length 0).
  Status allocate(TypeId type, std::uint32_t sequence_capacity = 0);
  void reset() noexcept;
  void* get() noexcept { return data_; }
  template <class T>
  T& as() noexcept {
    return *static_cast<T*>(data_);
  }

 private:
  void* data_ = nullptr;
  TypeId type_ = TypeId::GoLowCmd;
};

}  // namespace ace::dds
