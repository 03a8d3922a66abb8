#pragma once
// Little-endian field access into fixed wire buffers (Unitree's structs are packed and
// little-endian on every platform the SDK ships for). Callers check the buffer size once.

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <utility>

namespace ace::unitree::wire {

template <class T>
inline void put(std::span<std::uint8_t> buf, std::size_t at, T value) noexcept {
  static_assert(std::is_trivially_copyable_v<T>);
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  std::memcpy(buf.data() + at, bytes, sizeof(T));
}

template <class T>
inline T get(std::span<const std::uint8_t> buf, std::size_t at) noexcept {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, buf.data() + at, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace ace::unitree::wire
