#include "test/hand/fb_writer.hpp"

#include <cstring>

namespace ace::hand::test {
namespace {

class Writer {
 public:
  std::vector<std::uint8_t> out;

  void align4() {
    while (out.size() % 4 != 0) out.push_back(0);
  }
  template <typename T>
  void put(std::size_t pos, T v) {
    std::memcpy(out.data() + pos, &v, sizeof(T));
  }
  template <typename T>
  std::size_t append(T v) {
    const std::size_t pos = out.size();
    out.resize(pos + sizeof(T));
    put(pos, v);
    return pos;
  }
  void patch_offset(std::size_t field_pos, std::size_t target) {
    put(field_pos, static_cast<std::uint32_t>(target - field_pos));
  }

  std::size_t table(const FbTable& t) {
    int max_index = -1;
    for (const auto& [index, value] : t) max_index = index > max_index ? index : max_index;
    // Inline layout: soffset, then one 4-byte slot per field (u8 values use the first byte).
    const std::size_t vt_size = 4 + 2 * static_cast<std::size_t>(max_index + 1);
    align4();
    if ((out.size() + vt_size) % 4 != 0) out.push_back(0), out.push_back(0);
    const std::size_t vtable = out.size();
    out.resize(vtable + vt_size, 0);
    const std::size_t object = out.size();
    const std::size_t object_size = 4 + 4 * t.size();
    put(vtable, static_cast<std::uint16_t>(vt_size));
    put(vtable + 2, static_cast<std::uint16_t>(object_size));
    append(static_cast<std::int32_t>(object - vtable));
    std::vector<std::pair<std::size_t, const FbValue*>> pending;
    for (const auto& [index, value] : t) {
      const std::size_t slot = out.size();
      put(vtable + 4 + 2 * static_cast<std::size_t>(index),
          static_cast<std::uint16_t>(slot - object));
      switch (value.kind) {
        case FbValue::Kind::kU8:
          append(static_cast<std::uint8_t>(value.scalar));
          out.resize(slot + 4, 0);
          break;
        case FbValue::Kind::kI32:
          append(static_cast<std::int32_t>(value.scalar));
          break;
        case FbValue::Kind::kU32:
          append(static_cast<std::uint32_t>(value.scalar));
          break;
        default:
          append(std::uint32_t{0});
          pending.emplace_back(slot, &value);
      }
    }
    for (const auto& [slot, value] : pending) patch_offset(slot, child(*value));
    return object;
  }

  std::size_t child(const FbValue& v) {
    align4();
    switch (v.kind) {
      case FbValue::Kind::kTable:
        return table(*v.table);
      case FbValue::Kind::kTables: {
        const std::size_t pos = append(static_cast<std::uint32_t>(v.tables->size()));
        const std::size_t slots = out.size();
        out.resize(slots + 4 * v.tables->size(), 0);
        for (std::size_t i = 0; i < v.tables->size(); ++i) {
          patch_offset(slots + 4 * i, table((*v.tables)[i]));
        }
        return pos;
      }
      case FbValue::Kind::kInts: {
        const std::size_t pos = append(static_cast<std::uint32_t>(v.ints.size()));
        for (const std::int32_t i : v.ints) append(i);
        return pos;
      }
      case FbValue::Kind::kBytes:
      case FbValue::Kind::kString: {
        const std::size_t pos = append(static_cast<std::uint32_t>(v.bytes.size()));
        out.insert(out.end(), v.bytes.begin(), v.bytes.end());
        if (v.kind == FbValue::Kind::kString) out.push_back(0);
        return pos;
      }
      default:
        return 0;
    }
  }
};

FbValue scalar(FbValue::Kind kind, std::int64_t v) {
  FbValue value;
  value.kind = kind;
  value.scalar = v;
  return value;
}

}  // namespace

FbValue fb_u8(std::uint8_t v) {
  return scalar(FbValue::Kind::kU8, v);
}
FbValue fb_i32(std::int32_t v) {
  return scalar(FbValue::Kind::kI32, v);
}
FbValue fb_u32(std::uint32_t v) {
  return scalar(FbValue::Kind::kU32, v);
}

FbValue fb_table(FbTable t) {
  FbValue v;
  v.kind = FbValue::Kind::kTable;
  v.table = std::make_shared<FbTable>(std::move(t));
  return v;
}

FbValue fb_tables(std::vector<FbTable> t) {
  FbValue v;
  v.kind = FbValue::Kind::kTables;
  v.tables = std::make_shared<std::vector<FbTable>>(std::move(t));
  return v;
}

FbValue fb_ints(std::vector<std::int32_t> ints) {
  FbValue v;
  v.kind = FbValue::Kind::kInts;
  v.ints = std::move(ints);
  return v;
}

FbValue fb_bytes(std::vector<std::uint8_t> bytes) {
  FbValue v;
  v.kind = FbValue::Kind::kBytes;
  v.bytes = std::move(bytes);
  return v;
}

FbValue fb_string(const std::string& s) {
  FbValue v;
  v.kind = FbValue::Kind::kString;
  v.bytes.assign(s.begin(), s.end());
  return v;
}

std::vector<std::uint8_t> fb_finish(const FbTable& root, const char* identifier) {
  Writer w;
  w.append(std::uint32_t{0});
  w.out.insert(w.out.end(), identifier, identifier + 4);
  w.patch_offset(0, w.table(root));
  return w.out;
}

}  // namespace ace::hand::test
