// The transport on Cyclone DDS's C API.
#ifdef ACE_HAVE_CYCLONEDDS

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_serdata_default.h>
#include <dds/ddsi/q_protocol.h>

#include <unistd.h>
#include <atomic>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "hal/dds/cdr_size.hpp"
#include "hal/dds/dds.hpp"
#include "hal/dds/idl/ros2_msgs.h"
#include "hal/dds/idl/unitree_go.h"
#include "hal/dds/idl/unitree_hg.h"
#include "hal/dds/ros2_types.hpp"
#include "hal/dds/unitree_types.hpp"

namespace ace::dds {

// The project's structs must be the generated ones byte for byte: the CRC covers that image.
#define ACE_SAME_LAYOUT(ours, theirs, member) \
  static_assert(offsetof(ours, member) == offsetof(theirs, member), #ours "::" #member)
static_assert(sizeof(go::LowCmd) == sizeof(unitree_go_msg_dds__LowCmd_));
static_assert(sizeof(go::MotorCmd) == sizeof(unitree_go_msg_dds__MotorCmd_));
static_assert(sizeof(go::LowState) == sizeof(unitree_go_msg_dds__LowState_));
static_assert(sizeof(go::MotorState) == sizeof(unitree_go_msg_dds__MotorState_));
static_assert(sizeof(go::MotorCmds) == sizeof(unitree_go_msg_dds__MotorCmds_));
static_assert(sizeof(go::MotorStates) == sizeof(unitree_go_msg_dds__MotorStates_));
static_assert(sizeof(hg::LowCmd) == sizeof(unitree_hg_msg_dds__LowCmd_));
static_assert(sizeof(hg::LowState) == sizeof(unitree_hg_msg_dds__LowState_));
ACE_SAME_LAYOUT(go::LowCmd, unitree_go_msg_dds__LowCmd_, motor_cmd);
ACE_SAME_LAYOUT(go::LowCmd, unitree_go_msg_dds__LowCmd_, bms_cmd);
ACE_SAME_LAYOUT(go::LowCmd, unitree_go_msg_dds__LowCmd_, gpio);
ACE_SAME_LAYOUT(go::LowCmd, unitree_go_msg_dds__LowCmd_, crc);
ACE_SAME_LAYOUT(go::MotorCmd, unitree_go_msg_dds__MotorCmd_, q);
ACE_SAME_LAYOUT(go::MotorCmd, unitree_go_msg_dds__MotorCmd_, kd);
ACE_SAME_LAYOUT(go::LowState, unitree_go_msg_dds__LowState_, imu_state);
ACE_SAME_LAYOUT(go::LowState, unitree_go_msg_dds__LowState_, motor_state);
ACE_SAME_LAYOUT(go::LowState, unitree_go_msg_dds__LowState_, bms_state);
ACE_SAME_LAYOUT(go::LowState, unitree_go_msg_dds__LowState_, tick);
ACE_SAME_LAYOUT(go::LowState, unitree_go_msg_dds__LowState_, power_v);
ACE_SAME_LAYOUT(go::LowState, unitree_go_msg_dds__LowState_, crc);
ACE_SAME_LAYOUT(go::MotorState, unitree_go_msg_dds__MotorState_, q);
ACE_SAME_LAYOUT(go::MotorState, unitree_go_msg_dds__MotorState_, lost);
static_assert(offsetof(go::Sequence<go::MotorCmd>, buffer) ==
              offsetof(dds_sequence_unitree_go_msg_dds__MotorCmd_, _buffer));
static_assert(offsetof(go::Sequence<go::MotorCmd>, release) ==
              offsetof(dds_sequence_unitree_go_msg_dds__MotorCmd_, _release));
ACE_SAME_LAYOUT(hg::LowCmd, unitree_hg_msg_dds__LowCmd_, motor_cmd);
ACE_SAME_LAYOUT(hg::LowCmd, unitree_hg_msg_dds__LowCmd_, crc);
ACE_SAME_LAYOUT(hg::LowState, unitree_hg_msg_dds__LowState_, tick);
ACE_SAME_LAYOUT(hg::LowState, unitree_hg_msg_dds__LowState_, motor_state);
ACE_SAME_LAYOUT(hg::LowState, unitree_hg_msg_dds__LowState_, crc);
static_assert(sizeof(ros::Bool) == sizeof(std_msgs_msg_dds__Bool_));
static_assert(sizeof(ros::JointState) == sizeof(sensor_msgs_msg_dds__JointState_));
static_assert(sizeof(ros::PoseStamped) == sizeof(geometry_msgs_msg_dds__PoseStamped_));
static_assert(sizeof(ros::PoseArray) == sizeof(geometry_msgs_msg_dds__PoseArray_));
static_assert(sizeof(ros::TransformStamped) == sizeof(geometry_msgs_msg_dds__TransformStamped_));
static_assert(sizeof(ros::TFMessage) == sizeof(tf2_msgs_msg_dds__TFMessage_));
static_assert(sizeof(ros::KeyValue) == sizeof(diagnostic_msgs_msg_dds__KeyValue_));
static_assert(sizeof(ros::DiagnosticStatus) == sizeof(diagnostic_msgs_msg_dds__DiagnosticStatus_));
static_assert(sizeof(ros::DiagnosticArray) == sizeof(diagnostic_msgs_msg_dds__DiagnosticArray_));
ACE_SAME_LAYOUT(ros::JointState, sensor_msgs_msg_dds__JointState_, name);
ACE_SAME_LAYOUT(ros::JointState, sensor_msgs_msg_dds__JointState_, position);
ACE_SAME_LAYOUT(ros::JointState, sensor_msgs_msg_dds__JointState_, effort);
ACE_SAME_LAYOUT(ros::PoseStamped, geometry_msgs_msg_dds__PoseStamped_, pose);
ACE_SAME_LAYOUT(ros::PoseArray, geometry_msgs_msg_dds__PoseArray_, poses);
ACE_SAME_LAYOUT(ros::TransformStamped, geometry_msgs_msg_dds__TransformStamped_, child_frame_id);
ACE_SAME_LAYOUT(ros::TransformStamped, geometry_msgs_msg_dds__TransformStamped_, transform);
ACE_SAME_LAYOUT(ros::DiagnosticStatus, diagnostic_msgs_msg_dds__DiagnosticStatus_, name);
ACE_SAME_LAYOUT(ros::DiagnosticStatus, diagnostic_msgs_msg_dds__DiagnosticStatus_, hardware_id);
ACE_SAME_LAYOUT(ros::DiagnosticStatus, diagnostic_msgs_msg_dds__DiagnosticStatus_, values);
ACE_SAME_LAYOUT(ros::DiagnosticArray, diagnostic_msgs_msg_dds__DiagnosticArray_, status);
static_assert(offsetof(ros::Sequence<char*>, buffer) == offsetof(dds_sequence_string, _buffer));
static_assert(offsetof(ros::Sequence<char*>, release) == offsetof(dds_sequence_string, _release));
#undef ACE_SAME_LAYOUT

namespace {

const dds_topic_descriptor_t* descriptor(TypeId type) noexcept {
  switch (type) {
    case TypeId::GoLowCmd:
      return &unitree_go_msg_dds__LowCmd__desc;
    case TypeId::GoLowState:
      return &unitree_go_msg_dds__LowState__desc;
    case TypeId::GoMotorCmds:
      return &unitree_go_msg_dds__MotorCmds__desc;
    case TypeId::GoMotorStates:
      return &unitree_go_msg_dds__MotorStates__desc;
    case TypeId::HgLowCmd:
      return &unitree_hg_msg_dds__LowCmd__desc;
    case TypeId::HgLowState:
      return &unitree_hg_msg_dds__LowState__desc;
    case TypeId::RosBool:
      return &std_msgs_msg_dds__Bool__desc;
    case TypeId::RosJointState:
      return &sensor_msgs_msg_dds__JointState__desc;
    case TypeId::RosPoseStamped:
      return &geometry_msgs_msg_dds__PoseStamped__desc;
    case TypeId::RosPoseArray:
      return &geometry_msgs_msg_dds__PoseArray__desc;
    case TypeId::RosTFMessage:
      return &tf2_msgs_msg_dds__TFMessage__desc;
    case TypeId::RosDiagnosticArray:
      return &diagnostic_msgs_msg_dds__DiagnosticArray__desc;
  }
  return nullptr;
}

std::size_t sequence_element_size(TypeId type) noexcept {
  switch (type) {
    case TypeId::GoMotorCmds:
      return sizeof(go::MotorCmd);
    case TypeId::GoMotorStates:
      return sizeof(go::MotorState);
    default:
      return 0;
  }
}

// An upper bound of a sample's XCDR1 payload without serialising it (Cyclone's own
// get_serialized_size serialises into a fresh buffer): the Unitree types align to at most 4
// bytes, so no member takes more room in CDR than in the C struct; the ROS types' strings and
// sequences are counted exactly (hal/dds/cdr_size.hpp).
std::size_t cdr_bound(TypeId type, const void* sample) noexcept {
  if (const std::size_t exact = cdr_size(type, sample); exact > 0) return exact;
  switch (type) {
    case TypeId::GoMotorCmds:
      return 4 + static_cast<const go::MotorCmds*>(sample)->cmds.length * sizeof(go::MotorCmd);
    case TypeId::GoMotorStates:
      return 4 +
             static_cast<const go::MotorStates*>(sample)->states.length * sizeof(go::MotorState);
    default:
      return descriptor(type)->m_size;
  }
}

Status failed(const std::string& what, dds_return_t rc) {
  return Status::error("dds: " + what + ": " + dds_strretcode(rc));
}

// Cyclone creates a domain once per process; participants of one process share it.
struct DomainEntry {
  dds_entity_t domain = 0;
  std::string xml;
  int users = 0;
};
std::mutex& domain_mutex() {
  static std::mutex m;
  return m;
}
std::map<int, DomainEntry>& domains() {
  static std::map<int, DomainEntry> d;
  return d;
}

// Readers this process holds per (domain, topic). Cyclone delivers a sample to a reader in the
// same process by reference to the writer's serialized sample, and a writer must then not reuse
// it (measured: reused samples reached such readers corrupted), so writers take Cyclone's
// allocating path while a reader of their topic lives in the process.
// A fixed table (no heap: it lives for the process); a topic beyond it shares the last slot,
// which only ever disables the preallocated path more often.
struct LocalReaders {
  int domain = -1;
  char topic[96] = {};
  std::atomic<int> count{0};
};
std::atomic<int>* local_readers(int domain, const std::string& topic) {
  static std::mutex m;
  static LocalReaders table[64];
  std::lock_guard<std::mutex> lock(m);
  for (LocalReaders& e : table) {
    if (e.domain == domain && topic.compare(e.topic) == 0) return &e.count;
    if (e.domain == -1) {
      e.domain = domain;
      std::snprintf(e.topic, sizeof e.topic, "%s", topic.c_str());
      return &e.count;
    }
  }
  return &table[63].count;
}

Status join_domain(int domain, const std::string& xml) {
  std::lock_guard<std::mutex> lock(domain_mutex());
  auto it = domains().find(domain);
  if (it != domains().end()) {
    if (it->second.xml != xml) {
      return Status::error("dds: domain " + std::to_string(domain) +
                           " is already open in this process with another configuration");
    }
    ++it->second.users;
    return Status::ok();
  }
  DomainEntry e;
  e.xml = xml;
  if (!xml.empty()) {
    // CYCLONEDDS_URI, when set, still applies after the project's own settings.
    std::string config = xml;
    if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri != nullptr && *uri != '\0') {
      config += std::string(",") + uri;
    }
    e.domain = dds_create_domain(static_cast<dds_domainid_t>(domain), config.c_str());
    if (e.domain < 0) return failed("create domain " + std::to_string(domain), e.domain);
  }
  e.users = 1;
  domains()[domain] = e;
  return Status::ok();
}

void leave_domain(int domain) noexcept {
  std::lock_guard<std::mutex> lock(domain_mutex());
  auto it = domains().find(domain);
  if (it == domains().end()) return;
  if (--it->second.users > 0) return;
  if (it->second.domain > 0) (void)dds_delete(it->second.domain);
  domains().erase(it);
}

dds_qos_t* make_qos(const Qos& q) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos,
                       q.reliability == Reliability::Reliable ? DDS_RELIABILITY_RELIABLE
                                                              : DDS_RELIABILITY_BEST_EFFORT,
                       q.max_blocking);
  dds_qset_durability(qos, q.durability == Durability::TransientLocal
                               ? DDS_DURABILITY_TRANSIENT_LOCAL
                               : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth < 1 ? 1 : q.depth);
  return qos;
}

Status make_topic(Participant& p, const char* topic, TypeId type, dds_entity_t& out) {
  if (!p.is_open()) return Status::error(std::string("dds: ") + topic + ": participant not open");
  out = dds_create_topic(p.handle(), descriptor(type), topic, nullptr, nullptr);
  if (out < 0) return failed(std::string("topic ") + topic, out);
  return Status::ok();
}

template <class Get>
bool wait_for(std::uint32_t count, Nanos timeout, Get&& get) {
  const Nanos end = monotonic_now() + timeout;
  while (true) {
    if (get() >= count) return true;
    if (monotonic_now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

bool available() noexcept {
  return true;
}

Status Participant::open(const ParticipantConfig& config) {
  close();
  if (config.domain < 0 || config.domain > 232) {
    return Status::error("dds: domain " + std::to_string(config.domain) +
                         " out of range 0..232 (the DDSI port mapping)");
  }
  const std::string xml = participant_xml(config);
  if (Status s = join_domain(config.domain, xml); !s) return s;
  dds_qos_t* qos = nullptr;
  if (!config.user_data.empty()) {
    qos = dds_create_qos();
    dds_qset_userdata(qos, config.user_data.data(), config.user_data.size());
  }
  const dds_entity_t p =
      dds_create_participant(static_cast<dds_domainid_t>(config.domain), qos, nullptr);
  if (qos != nullptr) dds_delete_qos(qos);
  if (p < 0) {
    leave_domain(config.domain);
    return failed("create participant on domain " + std::to_string(config.domain) +
                      (config.interface.empty() ? "" : " (interface " + config.interface + ")"),
                  p);
  }
  handle_ = p;
  domain_ = config.domain;
  return Status::ok();
}

void Participant::close() noexcept {
  if (handle_ > 0) {
    (void)dds_delete(handle_);
    leave_domain(domain_);
  }
  handle_ = 0;
  domain_ = -1;
}

Status Writer::open(Participant& participant, const char* topic, TypeId type, const Qos& q,
                    const void* sample_for_instance) {
  close();
  if (Status s = make_topic(participant, topic, type, topic_); !s) return s;
  type_ = type;
  local_readers_ = local_readers(participant.domain(), topic);
  dds_qos_t* qos = make_qos(q);
  handle_ = dds_create_writer(participant.handle(), topic_, qos, nullptr);
  dds_delete_qos(qos);
  if (handle_ < 0) {
    const dds_return_t rc = handle_;
    handle_ = 0;
    return failed(std::string("writer on ") + topic, rc);
  }
  if (sample_for_instance != nullptr) {
    // Registering the (one, keyless) instance keeps Cyclone's instance entry alive; otherwise
    // every write looks it up afresh, allocates it and frees it again.
    dds_instance_handle_t ih = 0;
    if (const dds_return_t rc = dds_register_instance(handle_, &ih, sample_for_instance); rc < 0) {
      return failed(std::string("register the instance on ") + topic, rc);
    }
    if (Status s = prime_pool(participant, sample_for_instance); !s) {
      return std::move(s).context(topic);
    }
  }
  return Status::ok();
}

// Cyclone 0.10.2 recycles serialized samples (serdata) only up to 256 bytes; a LowCmd_ is 812.
// So the writer keeps a few serdata of its own, made by Cyclone for this very topic at set-up,
// and reserialises the next sample into one that Cyclone no longer references (reference count
// 1: ours), then hands it to dds_writecdr with an extra reference. A serdata is found by writing
// samples to a short-lived reader of our own on the topic and taking them back as serdata.
Status Writer::prime_pool(Participant& participant, const void* sample) {
  // A private topic of the same type (Cyclone shares one sertype per type in a domain), so that
  // no peer ever receives the priming samples: on rt/inspire/cmd they would move the hands.
  static std::atomic<int> serial{0};
  const std::string name = "ace_prime_" + std::to_string(::getpid()) + "_" +
                           std::to_string(serial.fetch_add(1, std::memory_order_relaxed));
  const dds_entity_t topic =
      dds_create_topic(participant.handle(), descriptor(type_), name.c_str(), nullptr, nullptr);
  if (topic < 0) return failed("pool topic", topic);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t reader = dds_create_reader(participant.handle(), topic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant.handle(), topic, qos, nullptr);
  dds_delete_qos(qos);
  if (reader < 0 || writer < 0) {
    (void)dds_delete(topic);
    return failed("pool endpoints", reader < 0 ? reader : writer);
  }
  for (int i = 0; i < kPool; ++i) (void)dds_write(writer, sample);
  struct ddsi_serdata* taken[kPool] = {};
  dds_sample_info_t infos[kPool];
  const dds_return_t n = dds_takecdr(reader, taken, kPool, infos, 0);
  (void)dds_delete(writer);
  (void)dds_delete(reader);
  (void)dds_delete(topic);
  if (n < 0) return failed("pool take", n);
  // Cyclone keeps one sertype per type and domain, so these serdata carry the writer's type and
  // dds_writecdr sends them as they are (another type would be converted, which allocates; the
  // allocation test would show it).
  pool_count_ = 0;
  for (int i = 0; i < n; ++i) {
    // Only the default XCDR1 serdata (the encoding write_pooled writes), and only data.
    const bool xcdr1 =
        taken[i]->ops == &ddsi_serdata_ops_cdr_nokey || taken[i]->ops == &ddsi_serdata_ops_cdr;
    if (!xcdr1 || !infos[i].valid_data || taken[i]->kind != SDK_DATA) {
      ddsi_serdata_unref(taken[i]);
      continue;
    }
    pool_[pool_count_++] = taken[i];
  }
  pool_next_ = 0;
  return Status::ok();
}

bool Writer::write_pooled(const void* sample) noexcept {
  for (int k = 0; k < pool_count_; ++k) {
    const int i = (pool_next_ + k) % pool_count_;
    auto* c = static_cast<struct ddsi_serdata*>(pool_[i]);
    if (ddsrt_atomic_ld32(&c->refc) != 1) continue;  // Cyclone still holds it (history, queue)
    auto* d = reinterpret_cast<ddsi_serdata_default*>(c);
    const auto* type = reinterpret_cast<const ddsi_sertype_default*>(c->type);
    // Never let the stream grow: its buffer sits inside the serdata.
    if (cdr_bound(type_, sample) > d->size) return false;
    dds_ostreamLE_t os;
    os.x.m_buffer = reinterpret_cast<unsigned char*>(d->data);
    os.x.m_size = d->size;
    os.x.m_index = 0;
    os.x.m_xcdr_version = CDR_ENC_VERSION_1;
    if (!dds_stream_write_sampleLE(&os, sample, type) ||
        os.x.m_buffer != reinterpret_cast<unsigned char*>(d->data)) {
      return false;
    }
    d->pos = os.x.m_index;
    pool_next_ = (i + 1) % pool_count_;
    ddsi_serdata_ref(c);  // dds_writecdr consumes one; ours stays
    return dds_writecdr(handle_, c) >= 0;
  }
  return false;
}

void Writer::close() noexcept {
  for (int i = 0; i < pool_count_; ++i)
    ddsi_serdata_unref(static_cast<struct ddsi_serdata*>(pool_[i]));
  pool_count_ = 0;
  if (handle_ > 0) (void)dds_delete(handle_);
  // The topic belongs to the participant; it goes with it.
  handle_ = 0;
  topic_ = 0;
}

bool Writer::write(const void* sample) noexcept {
  if (handle_ <= 0) return false;
  if (pool_count_ > 0 &&
      static_cast<std::atomic<int>*>(local_readers_)->load(std::memory_order_acquire) == 0) {
    if (write_pooled(sample)) {
      ++written_;
      return true;
    }
    ++pool_misses_;
  }
  if (dds_write(handle_, sample) < 0) {
    ++refused_;
    return false;
  }
  ++written_;
  return true;
}

std::uint32_t Writer::matched() const noexcept {
  dds_publication_matched_status_t st{};
  if (handle_ <= 0 || dds_get_publication_matched_status(handle_, &st) < 0) return 0;
  return st.current_count;
}

bool Writer::wait_matched(std::uint32_t count, Nanos timeout) const noexcept {
  return wait_for(count, timeout, [this] { return matched(); });
}

Status Reader::open(Participant& participant, const char* topic, TypeId type, const Qos& q,
                    int max_batch) {
  close();
  if (max_batch < 1) max_batch = 1;
  if (max_batch > 1 && (descriptor(type)->m_flagset & DDS_TOPIC_FIXED_SIZE) == 0) {
    return Status::error(std::string("dds: reader on ") + topic +
                         ": batches of more than one sample need a fixed-size type");
  }
  if (Status s = make_topic(participant, topic, type, topic_); !s) return s;
  dds_qos_t* qos = make_qos(q);
  handle_ = dds_create_reader(participant.handle(), topic_, qos, nullptr);
  dds_delete_qos(qos);
  if (handle_ < 0) {
    const dds_return_t rc = handle_;
    handle_ = 0;
    return failed(std::string("reader on ") + topic, rc);
  }
  max_batch_ = max_batch;
  local_readers_ = local_readers(participant.domain(), topic);
  static_cast<std::atomic<int>*>(local_readers_)->fetch_add(1, std::memory_order_acq_rel);
  buffers_.assign(static_cast<std::size_t>(max_batch), nullptr);
  infos_.assign(static_cast<std::size_t>(max_batch) * sizeof(dds_sample_info_t), 0);
  return Status::ok();
}

bool Reader::wait_for_data(Nanos timeout) noexcept {
  if (handle_ <= 0) return false;
  if (waitset_ <= 0) {
    waitset_ = dds_create_waitset(DDS_CYCLONEDDS_HANDLE);
    const dds_entity_t condition = dds_create_readcondition(handle_, DDS_ANY_STATE);
    if (waitset_ <= 0 || condition <= 0 || dds_waitset_attach(waitset_, condition, 0) < 0) {
      return false;
    }
  }
  return dds_waitset_wait(waitset_, nullptr, 0, timeout) > 0;
}

void Reader::close() noexcept {
  if (waitset_ > 0) (void)dds_delete(waitset_);
  waitset_ = 0;
  if (handle_ > 0) {
    (void)dds_delete(handle_);
    static_cast<std::atomic<int>*>(local_readers_)->fetch_sub(1, std::memory_order_acq_rel);
  }
  handle_ = 0;
  topic_ = 0;
}

int Reader::take(void* first, std::size_t stride, Nanos now) noexcept {
  if (handle_ <= 0) return -1;
  auto* base = static_cast<unsigned char*>(first);
  for (int i = 0; i < max_batch_; ++i) buffers_[static_cast<std::size_t>(i)] = base + i * stride;
  auto* infos = reinterpret_cast<dds_sample_info_t*>(infos_.data());
  const dds_return_t n = dds_take(handle_, buffers_.data(), infos, static_cast<size_t>(max_batch_),
                                  static_cast<uint32_t>(max_batch_));
  if (n < 0) return -1;
  int valid = 0;
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;  // a dispose or unregister notice, not data
    if (valid != i) std::memcpy(base + valid * stride, base + i * stride, stride);
    ++valid;
  }
  if (valid > 0) {
    last_sample_at_ = now;
    samples_ += static_cast<std::uint64_t>(valid);
  }
  return valid;
}

std::uint32_t Reader::matched() const noexcept {
  dds_subscription_matched_status_t st{};
  if (handle_ <= 0 || dds_get_subscription_matched_status(handle_, &st) < 0) return 0;
  return st.current_count;
}

bool Reader::wait_matched(std::uint32_t count, Nanos timeout) const noexcept {
  return wait_for(count, timeout, [this] { return matched(); });
}

Status OwnedSample::allocate(TypeId type, std::uint32_t sequence_capacity) {
  reset();
  const dds_topic_descriptor_t* d = descriptor(type);
  data_ = dds_alloc(d->m_size);  // zeroed
  if (data_ == nullptr) return Status::error("dds: out of memory for a sample");
  type_ = type;
  const std::size_t element = sequence_element_size(type);
  if (element > 0 && sequence_capacity > 0) {
    // MotorCmds_ and MotorStates_ are one sequence each, at the start of the sample.
    auto* seq = static_cast<go::Sequence<unsigned char>*>(data_);
    seq->buffer = static_cast<unsigned char*>(dds_alloc(element * sequence_capacity));
    if (seq->buffer == nullptr) return Status::error("dds: out of memory for a sequence");
    seq->maximum = sequence_capacity;
    seq->length = 0;
    seq->release = true;
  }
  return Status::ok();
}

void OwnedSample::reset() noexcept {
  if (data_ != nullptr) dds_sample_free(data_, descriptor(type_), DDS_FREE_ALL);
  data_ = nullptr;
}

}  // namespace ace::dds

#endif
