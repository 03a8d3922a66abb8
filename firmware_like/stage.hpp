#pragma once
// A stage is one preallocated piece of the pipeline with a fixed lifecycle:
//
//   configure()  allocate and open everything, validate; may fail with a clear message
//   activate()   last preparation before the first step (e.g. safe enable); may fail
//   step()       once per cycle of its loop: no allocation, no locks, no blocking, bounded time
//   deactivate() leave the active state safely (e.g. hold the robot)
//   shutdown()   release everything
//
// Stages talk to each other only through rings and latest-value channels set up before
// configure; a loop runs its stages in the fixed order they were added.

#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"

namespace ace {

struct CycleInfo {
  std::uint64_t cycle = 0;  // 0 for the first step after activate
  Nanos deadline = 0;       // the absolute time this cycle was scheduled for
  Nanos start = 0;          // when it actually began
  Nanos period = 0;
};

class Stage {
 public:
  virtual ~Stage() = default;
  virtual const char* name() const noexcept = 0;
  virtual Status configure() { return Status::ok(); }
  virtual Status activate() { return Status::ok(); }
  virtual void step(const CycleInfo& cycle) noexcept = 0;
  virtual void deactivate() noexcept {}
  virtual void shutdown() noexcept {}
};

enum class StageState : std::uint8_t { Unconfigured, Inactive, Active, Finalized };
const char* to_string(StageState s) noexcept;

}  // namespace ace
