#include "hal/xarm/frame_assembler.hpp"

#include <algorithm>
#include <cstring>

#include "hal/xarm/wire.hpp"

namespace ace::xarm {

void FrameAssembler::compact() noexcept {
  if (consumed_ == 0) return;
  std::memmove(buffer_.data(), buffer_.data() + consumed_, size_ - consumed_);
  size_ -= consumed_;
  consumed_ = 0;
}

std::size_t FrameAssembler::feed(std::span<const std::uint8_t> bytes) noexcept {
  compact();
  const std::size_t n = std::min(bytes.size(), buffer_.size() - size_);
  if (n > 0) std::memcpy(buffer_.data() + size_, bytes.data(), n);
  size_ += n;
  return n;
}

std::size_t FrameAssembler::frame_size() const noexcept {
  const std::uint8_t* p = buffer_.data();
  if (framing_ == Framing::Report) {
    if (size_ < 4) return 0;
    const std::uint32_t total = read_u32_be(p);
    if (total < kMinReportFrame || total > kMaxReportFrame) return SIZE_MAX;
    return total;
  }
  if (size_ < kControlHeaderSize) return 0;
  const std::size_t total = kControlHeaderSize + read_u16_be(p + 4);
  const std::size_t min = framing_ == Framing::ControlReply ? kMinReplyFrame : kMinRequestFrame;
  if (total < min || total > kMaxControlFrame) return SIZE_MAX;
  return total;
}

AssembleEvent FrameAssembler::next(std::span<const std::uint8_t>& frame) noexcept {
  compact();
  const std::size_t total = frame_size();
  if (total == SIZE_MAX) {
    reset();
    return AssembleEvent::Malformed;
  }
  if (total == 0 || size_ < total) return AssembleEvent::NeedMore;
  frame = std::span<const std::uint8_t>(buffer_.data(), total);
  consumed_ = total;
  return AssembleEvent::Frame;
}

void FrameAssembler::reset() noexcept {
  size_ = 0;
  consumed_ = 0;
}

}  // namespace ace::xarm
