#pragma once
// Result of set-up work (configure, open, parse). Set-up may allocate, so the message is a
// std::string; hot-path code reports through fault bits and enums instead.

#include <string>
#include <utility>

namespace ace {

class [[nodiscard]] Status {
 public:
  static Status ok() { return Status(); }
  static Status error(std::string message) { return Status(std::move(message)); }

  bool is_ok() const { return !failed_; }
  explicit operator bool() const { return is_ok(); }
  const std::string& message() const { return message_; }

  // Prefixes the message with where it happened ("stage 'exo': ..."), keeping the cause.
  Status context(const std::string& where) && {
    if (failed_) message_ = where + ": " + message_;
    return std::move(*this);
  }

 private:
  Status() = default;
  explicit Status(std::string message) : failed_(true), message_(std::move(message)) {}

  bool failed_ = false;
  std::string message_;
};

}  // namespace ace
