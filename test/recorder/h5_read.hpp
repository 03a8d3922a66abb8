#pragma once
// Minimal independent HDF5 reads for tests: the whole dataset as doubles / int64 plus its
// shape, and scalar attributes. Written against the C API directly, not the recorder's code.

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ace::recorder::test {

struct Array {
  std::vector<hsize_t> shape;
  std::vector<double> values;
  bool ok = false;
};

inline Array read_doubles(const std::string& file, const std::string& path) {
  Array a;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return a;
  const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t s = H5Dget_space(d);
    const int rank = H5Sget_simple_extent_ndims(s);
    a.shape.resize(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(s, a.shape.data(), nullptr);
    std::size_t n = 1;
    for (hsize_t x : a.shape) n *= x;
    a.values.resize(n);
    a.ok = n == 0 ||
           H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()) >= 0;
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return a;
}

inline bool has_attribute(const std::string& file, const char* name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const bool found = H5Aexists(f, name) > 0;
  H5Fclose(f);
  return found;
}

inline std::int64_t int_attribute(const std::string& file, const char* name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::int64_t v = -1;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
  }
  H5Fclose(f);
  return v;
}

inline std::string string_attribute(const std::string& file, const char* name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::string out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  if (a >= 0) {
    const hid_t file_type = H5Aget_type(a);
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5Tget_cset(file_type));
    H5Tclose(file_type);
    char* text = nullptr;
    if (H5Aread(a, t, &text) >= 0 && text != nullptr) {
      out = text;
      H5free_memory(text);
    }
    H5Tclose(t);
    H5Aclose(a);
  }
  H5Fclose(f);
  return out;
}

}  // namespace ace::recorder::test
