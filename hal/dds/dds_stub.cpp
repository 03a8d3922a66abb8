// The transport in a build without Cyclone DDS: every open fails and says why.
#ifndef ACE_HAVE_CYCLONEDDS

#include <cstdlib>

#include "hal/dds/dds.hpp"

namespace ace::dds {

namespace {
Status missing() {
  return Status::error(
      "dds: this build of ace has no Cyclone DDS (install cyclonedds-dev and rebuild; the ARM64 "
      "sysroot needs it too)");
}
}  // namespace

bool available() noexcept {
  return false;
}
Status Participant::open(const ParticipantConfig&) {
  return missing();
}
void Participant::close() noexcept {}
Status Writer::open(Participant&, const char*, TypeId, const Qos&, const void*) {
  return missing();
}
void Writer::close() noexcept {}
bool Writer::write(const void*) noexcept {
  return false;
}
std::uint32_t Writer::matched() const noexcept {
  return 0;
}
bool Writer::wait_matched(std::uint32_t, Nanos) const noexcept {
  return false;
}
Status Reader::open(Participant&, const char*, TypeId, const Qos&, int) {
  return missing();
}
void Reader::close() noexcept {}
bool Reader::wait_for_data(Nanos) noexcept {
  return false;
}
int Reader::take(void*, std::size_t, Nanos) noexcept {
  return -1;
}
std::uint32_t Reader::matched() const noexcept {
  return 0;
}
bool Reader::wait_matched(std::uint32_t, Nanos) const noexcept {
  return false;
}
Status OwnedSample::allocate(TypeId, std::uint32_t) {
  return missing();
}
void OwnedSample::reset() noexcept {}

}  // namespace ace::dds

#endif
