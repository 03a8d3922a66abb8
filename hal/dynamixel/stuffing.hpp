#pragma once
// Byte stuffing of Protocol 2.0: inside instruction + parameters every FF FF FD gets an extra
// FD so the receiver never mistakes data for a header.

#include <cstddef>
#include <cstdint>
#include <span>

namespace ace::dxl {

// Number of FD bytes stuffing would add to `raw`.
std::size_t stuffing_overhead(std::span<const std::uint8_t> raw) noexcept;

// Stuffs buf[0, length) in place. Returns the new length, or 0 when it would exceed buf.size().
std::size_t stuff_in_place(std::span<std::uint8_t> buf, std::size_t length) noexcept;

// Removes stuffing from `in` into `out` (which may be shorter than `in` by the removed bytes).
// Returns the unstuffed length, or 0 with `in` non-empty when `out` is too small.
std::size_t unstuff(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) noexcept;

}  // namespace ace::dxl
