#pragma once
// Reassembles length-prefixed frames from a TCP byte stream (frames arrive split across and
// merged within reads). Two framings share it:
//   Control: the 6-byte port-502 header, its u16 BE length at offset 4 counts the bytes after it.
//   Report:  a u32 BE total length at offset 0 that includes itself.
// A length outside the framing's bounds means the stream is out of step; there is no way to
// find the next frame in a TCP stream reliably, so the assembler reports Malformed and drops
// everything buffered. Fixed storage; never allocates.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace ace::xarm {

enum class Framing : std::uint8_t { ControlRequest, ControlReply, Report };

// Length bounds per framing (whole frame, header included).
constexpr std::size_t kControlHeaderSize = 6;
constexpr std::size_t kMinRequestFrame = kControlHeaderSize + 1;  // register byte
constexpr std::size_t kMinReplyFrame = kControlHeaderSize + 2;    // register + state byte
constexpr std::size_t kMaxControlFrame = kControlHeaderSize + 300;
constexpr std::size_t kMinReportFrame = 87;
constexpr std::size_t kMaxReportFrame = 1024;

enum class AssembleEvent : std::uint8_t { NeedMore, Frame, Malformed };

class FrameAssembler {
 public:
  explicit FrameAssembler(Framing framing) noexcept : framing_(framing) {}

  // Copies as many bytes as fit; returns how many were taken. Call next() until NeedMore
  // before feeding the rest.
  std::size_t feed(std::span<const std::uint8_t> bytes) noexcept;
  // On Frame, `frame` views the whole frame until the next feed()/next()/reset().
  AssembleEvent next(std::span<const std::uint8_t>& frame) noexcept;
  void reset() noexcept;

  // Bytes held that do not yet form a frame (after next() returned NeedMore).
  std::size_t buffered() const noexcept { return size_ - consumed_; }
  std::size_t free_space() const noexcept { return buffer_.size() - buffered(); }

 private:
  void compact() noexcept;
  // Whole frame size from the buffered prefix: 0 = need more bytes, SIZE_MAX = impossible.
  std::size_t frame_size() const noexcept;

  Framing framing_;
  std::array<std::uint8_t, 2 * kMaxReportFrame> buffer_{};
  std::size_t size_ = 0;
  std::size_t consumed_ = 0;  // bytes of the frame handed out by the last next()
};

}  // namespace ace::xarm
