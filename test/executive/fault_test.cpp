#include "firmware_like/fault.hpp"

#include <CppUTest/TestHarness.h>

#include <cstring>

using ace::Fault;
using ace::FaultWord;

TEST_GROUP(FaultWord){};

TEST(FaultWord, RaiseClearAndLatch) {
  FaultWord w;
  CHECK_FALSE(w.any_active());
  w.raise(Fault::EStop);
  CHECK_TRUE(w.active(Fault::EStop));
  CHECK_FALSE(w.active(Fault::LoopOverrun));
  w.clear(Fault::EStop);
  CHECK_FALSE(w.active(Fault::EStop));
  CHECK_TRUE(w.latched(Fault::EStop));  // a short fault still shows
  w.reset_latched();
  CHECK_FALSE(w.latched(Fault::EStop));
}

TEST(FaultWord, EveryFaultHasAUniqueNameAndAMessage) {
  for (int i = 0; i < static_cast<int>(Fault::Count); ++i) {
    const auto& info = ace::fault_info(static_cast<Fault>(i));
    CHECK_TRUE(std::strlen(info.name) > 0);
    CHECK_TRUE(std::strlen(info.message) > 10);
    for (int j = 0; j < i; ++j) {
      CHECK_FALSE(std::strcmp(info.name, ace::fault_info(static_cast<Fault>(j)).name) == 0);
    }
    Fault back{};
    CHECK_TRUE(ace::fault_from_name(info.name, back));
    CHECK_EQUAL(i, static_cast<int>(back));
  }
  Fault unused{};
  CHECK_FALSE(ace::fault_from_name("no_such_fault", unused));
}

TEST(FaultWord, FormatsNamesAndMessages) {
  char buf[256];
  ace::format_fault_names(0, buf, sizeof buf);
  STRCMP_EQUAL("none", buf);
  const auto bits = ace::fault_bit(Fault::LoopOverrun) | ace::fault_bit(Fault::EStop);
  ace::format_fault_names(bits, buf, sizeof buf);
  STRCMP_EQUAL("loop_overrun,estop", buf);
  ace::format_fault_messages(ace::fault_bit(Fault::EStop), buf, sizeof buf);
  STRCMP_EQUAL("estop: emergency stop requested; robot commands are blocked until reset\n", buf);
}

TEST(FaultWord, FormattingTruncatesSafely) {
  char buf[6];
  const auto n = ace::format_fault_names(ace::fault_bit(Fault::LoopOverrun), buf, sizeof buf);
  CHECK_EQUAL(5u, n);
  STRCMP_EQUAL("loop_", buf);
  char none[1] = {'x'};
  ace::format_fault_names(ace::fault_bit(Fault::EStop), none, sizeof none);
  CHECK_EQUAL('\0', none[0]);
}
