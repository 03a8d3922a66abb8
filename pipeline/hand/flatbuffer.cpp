#include "pipeline/hand/flatbuffer.hpp"

#include <limits>

namespace ace::hand::fb {

void Reader::fail(const std::string& message) {
  if (failed_) return;
  failed_ = true;
  error_ = message;
}

Table Reader::root(const char* file_identifier) {
  if (bytes_.size() < 8) {
    fail("file is " + std::to_string(bytes_.size()) + " bytes, too short for a flatbuffer");
    return {};
  }
  // uoffsets are 32-bit, so a larger buffer cannot be addressed completely.
  if (bytes_.size() > std::numeric_limits<std::uint32_t>::max()) {
    fail("file is larger than 4 GiB");
    return {};
  }
  if (file_identifier != nullptr && std::memcmp(bytes_.data() + 4, file_identifier, 4) != 0) {
    fail(std::string("file identifier is not \"") + file_identifier + "\"");
    return {};
  }
  const std::size_t pos = follow(0, "root table offset");
  if (failed_) return {};
  return table_object(pos, "root table");
}

std::size_t Reader::follow(std::size_t pos, const char* what) {
  if (failed_) return 0;
  if (!in_bounds(pos, 4)) {
    fail(std::string(what) + ": offset field at " + std::to_string(pos) + " is outside the file");
    return 0;
  }
  const std::uint64_t target = static_cast<std::uint64_t>(pos) + load<std::uint32_t>(pos);
  if (target == pos || target >= bytes_.size()) {
    fail(std::string(what) + ": offset at " + std::to_string(pos) + " points to " +
         std::to_string(target) + ", outside the " + std::to_string(bytes_.size()) + "-byte file");
    return 0;
  }
  return static_cast<std::size_t>(target);
}

Table Reader::table_object(std::size_t pos, const char* what) {
  if (failed_) return {};
  if (!in_bounds(pos, 4)) {
    fail(std::string(what) + ": table at " + std::to_string(pos) + " is outside the file");
    return {};
  }
  const std::int64_t vtable = static_cast<std::int64_t>(pos) - load<std::int32_t>(pos);
  if (vtable < 0 || !in_bounds(static_cast<std::size_t>(vtable), 4)) {
    fail(std::string(what) + ": vtable of table at " + std::to_string(pos) +
         " is outside the file");
    return {};
  }
  Table t;
  t.pos = pos;
  t.vtable = static_cast<std::size_t>(vtable);
  t.vtable_size = load<std::uint16_t>(t.vtable);
  t.object_size = load<std::uint16_t>(t.vtable + 2);
  if (t.vtable_size < 4 || t.vtable_size % 2 != 0 || !in_bounds(t.vtable, t.vtable_size)) {
    fail(std::string(what) + ": vtable at " + std::to_string(t.vtable) + " has a bad size " +
         std::to_string(t.vtable_size));
    return {};
  }
  if (t.object_size < 4 || !in_bounds(pos, t.object_size)) {
    fail(std::string(what) + ": table at " + std::to_string(pos) + " claims " +
         std::to_string(t.object_size) + " bytes, beyond the end of the file");
    return {};
  }
  t.present = true;
  return t;
}

std::size_t Reader::field(const Table& table, int index, std::size_t value_size, const char* what) {
  if (failed_ || !table.present) return 0;
  const std::size_t slot = 4 + 2 * static_cast<std::size_t>(index);
  if (slot + 2 > table.vtable_size) return 0;
  const std::size_t offset = load<std::uint16_t>(table.vtable + slot);
  if (offset == 0) return 0;
  if (offset < 4 || offset + value_size > table.object_size) {
    fail(std::string(what) + ": field lies outside its " + std::to_string(table.object_size) +
         "-byte table");
    return 0;
  }
  return table.pos + offset;
}

std::uint8_t Reader::u8(const Table& table, int index, std::uint8_t fallback, const char* what) {
  const std::size_t pos = field(table, index, 1, what);
  return pos == 0 ? fallback : load<std::uint8_t>(pos);
}

std::int32_t Reader::i32(const Table& table, int index, std::int32_t fallback, const char* what) {
  const std::size_t pos = field(table, index, 4, what);
  return pos == 0 ? fallback : load<std::int32_t>(pos);
}

std::uint32_t Reader::u32(const Table& table, int index, std::uint32_t fallback, const char* what) {
  const std::size_t pos = field(table, index, 4, what);
  return pos == 0 ? fallback : load<std::uint32_t>(pos);
}

std::uint64_t Reader::u64(const Table& table, int index, std::uint64_t fallback, const char* what) {
  const std::size_t pos = field(table, index, 8, what);
  return pos == 0 ? fallback : load<std::uint64_t>(pos);
}

Table Reader::table(const Table& parent, int index, const char* what) {
  const std::size_t pos = field(parent, index, 4, what);
  if (pos == 0) return {};
  const std::size_t target = follow(pos, what);
  if (failed_) return {};
  return table_object(target, what);
}

Vector Reader::vector_object(std::size_t pos, std::size_t element_size, const char* what) {
  if (failed_) return {};
  if (!in_bounds(pos, 4)) {
    fail(std::string(what) + ": vector at " + std::to_string(pos) + " is outside the file");
    return {};
  }
  Vector v;
  v.size = load<std::uint32_t>(pos);
  v.data = pos + 4;
  v.element_size = element_size;
  const std::uint64_t bytes = static_cast<std::uint64_t>(v.size) * element_size;
  if (bytes > bytes_.size() - v.data) {
    fail(std::string(what) + ": vector of " + std::to_string(v.size) + " elements at " +
         std::to_string(pos) + " runs past the end of the file");
    return {};
  }
  return v;
}

Vector Reader::vector(const Table& table, int index, std::size_t element_size, const char* what) {
  const std::size_t pos = field(table, index, 4, what);
  if (pos == 0) return {};
  const std::size_t target = follow(pos, what);
  if (failed_) return {};
  return vector_object(target, element_size, what);
}

std::string Reader::string(const Table& table, int index, const char* what) {
  const Vector v = vector(table, index, 1, what);
  if (failed_ || v.size == 0) return {};
  return std::string(reinterpret_cast<const char*>(bytes_.data() + v.data), v.size);
}

Table Reader::table_at(const Vector& vector, std::uint32_t i, const char* what) {
  if (failed_) return {};
  if (i >= vector.size || vector.element_size != 4) {
    fail(std::string(what) + ": element " + std::to_string(i) + " of a " +
         std::to_string(vector.size) + "-element vector");
    return {};
  }
  const std::size_t target = follow(vector.data + 4 * static_cast<std::size_t>(i), what);
  if (failed_) return {};
  return table_object(target, what);
}

std::int32_t Reader::i32_at(const Vector& vector, std::uint32_t i, const char* what) {
  if (failed_) return 0;
  if (i >= vector.size || vector.element_size != 4) {
    fail(std::string(what) + ": element " + std::to_string(i) + " of a " +
         std::to_string(vector.size) + "-element vector");
    return 0;
  }
  return load<std::int32_t>(vector.data + 4 * static_cast<std::size_t>(i));
}

std::span<const std::uint8_t> Reader::bytes_of(const Vector& vector) const {
  if (vector.size == 0) return {};
  return bytes_.subspan(vector.data, static_cast<std::size_t>(vector.size) * vector.element_size);
}

}  // namespace ace::hand::fb
