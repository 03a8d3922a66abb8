#pragma once
// Reading and writing the scalar attributes of an episode file (UTF-8 variable-length strings
// and 64-bit integers, which h5py returns as str and int). Only compiled where <hdf5.h> exists.

#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <string>

namespace ace::recorder {

// Replace any existing attribute of that name.
bool write_string_attribute(hid_t object, const char* name, const std::string& value);
bool write_int_attribute(hid_t object, const char* name, std::int64_t value);

// The attribute as text (strings as they are, integers and floats printed); nullopt when it is
// missing or of another kind.
std::optional<std::string> read_attribute_text(hid_t object, const char* name);
std::optional<std::int64_t> read_int_attribute(hid_t object, const char* name);

}  // namespace ace::recorder
