#pragma once
// A whole-pipeline test's pipeline, owned by its CppUTest group: begin() in setup(), end() in
// teardown(). A failed check leaves the test body at once (CppUTest longjmps), so a pipeline
// held by the body would keep its loops and emulator threads running into the next test;
// teardown still stops this one. The pipeline's threads allocate while CppUTest switches its
// per-test accounting, so these tests run with plain new/delete (the loops' own allocations are
// still counted by the pipeline's guard).

#include <memory>

#include "app/run/pipeline.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

namespace ace::test_support {

class OwnedPipeline {
 public:
  void begin() {
    MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
    pipeline_ = std::make_unique<app::Pipeline>();
  }
  void end() {
    if (pipeline_) pipeline_->stop();
    pipeline_.reset();
    MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
  }
  app::Pipeline* operator->() const noexcept { return pipeline_.get(); }
  app::Pipeline& operator*() const noexcept { return *pipeline_; }

 private:
  std::unique_ptr<app::Pipeline> pipeline_;
};

}  // namespace ace::test_support
