// Episode metadata text (task, operator): what is refused and why. Found by grpc_control_fuzz:
// a task "st\0\0\0" sent over gRPC was accepted and recorded as "st".

#include "pipeline/recorder/metadata_text.hpp"

#include <string>

#include <CppUTest/TestHarness.h>

using ace::recorder::check_metadata_text;

TEST_GROUP(MetadataText){};

TEST(MetadataText, PlainTextInAnyScriptIsAccepted) {
  for (const char* ok : {"", "stack the cups", "Becher stapeln \xE2\x98\x95",
                         "\xF0\x9F\xA4\x96 pour", "a/b: c (d) #1"}) {
    CHECK_TEXT(check_metadata_text(ok, "task").is_ok(), ok);
  }
  CHECK(check_metadata_text(std::string(256, 'a'), "task").is_ok());
}

TEST(MetadataText, ControlBytesBadUtf8AndLengthAreRefused) {
  const struct {
    std::string text;
    const char* says;
  } bad[] = {
      {std::string("st\0\0\0", 5), "control character (byte 0 at 2)"},
      {"two\nlines", "control character (byte 10 at 3)"},
      {"tab\there", "control character"},
      {"del\x7f", "control character"},
      {"\xC0\xAF", "not valid UTF-8"},          // an overlong '/'
      {"\x80", "not valid UTF-8"},              // a lone continuation byte
      {"\xED\xA0\x80", "not valid UTF-8"},      // a surrogate
      {"\xF4\x90\x80\x80", "not valid UTF-8"},  // past U+10FFFF
      {"\xE2\x98", "not valid UTF-8"},          // cut short
      {std::string(257, 'a'), "257 bytes; at most 256"},
  };
  for (const auto& b : bad) {
    const ace::Status s = check_metadata_text(b.text, "task");
    CHECK_FALSE(s.is_ok());
    CHECK_TEXT(s.message().find(b.says) != std::string::npos, s.message().c_str());
    CHECK_TEXT(s.message().rfind("task ", 0) == 0, s.message().c_str());
  }
}
