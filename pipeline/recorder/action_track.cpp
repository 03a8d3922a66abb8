#include "pipeline/recorder/action_track.hpp"

#include <cmath>
#include <mutex>

#include "pipeline/recorder/h5_lock.hpp"

#if __has_include(<hdf5.h>)
#include "pipeline/recorder/h5_handle.hpp"

namespace ace::recorder {

namespace {

constexpr hsize_t kMaxRows = 1ull << 27;  // 37 h at 1 kHz
constexpr hsize_t kMaxWidth = 64;

template <class T>
Status read_all(hid_t file, const char* path, hid_t mem_type, int rank, hsize_t dims[2],
                std::vector<T>& out) {
  H5Id ds(H5Dopen2(file, path, H5P_DEFAULT));
  if (!ds.valid()) return Status::error(std::string(path) + " is missing");
  H5Id space(H5Dget_space(ds.get()));
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != rank)
    return Status::error(std::string(path) + " must have " + std::to_string(rank) +
                         (rank == 1 ? " axis" : " axes"));
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[0] > kMaxRows || (rank == 2 && (dims[1] == 0 || dims[1] > kMaxWidth)))
    return Status::error(std::string(path) + " has an implausible shape");
  std::size_t n = dims[0];
  if (rank == 2) n *= dims[1];
  out.resize(n);
  if (n > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    return Status::error(std::string(path) + " cannot be read");
  return Status::ok();
}

}  // namespace

Status read_action_track(const std::string& path, ActionTrack& out) {
  out = ActionTrack{};
  std::scoped_lock lock(hdf5_mutex());
  silence_hdf5_errors();
  H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) return Status::error("cannot open episode '" + path + "' as HDF5");
  hsize_t action_dims[2] = {0, 0}, stamp_dims[2] = {0, 0};
  Status s = read_all(file.get(), "/action", H5T_NATIVE_DOUBLE, 2, action_dims, out.values);
  if (s)
    s = read_all(file.get(), "/timestamps/control", H5T_NATIVE_INT64, 1, stamp_dims, out.stamps);
  if (!s) return std::move(s).context(path);
  out.width = action_dims[1];
  if (action_dims[0] != stamp_dims[0])
    return Status::error(path + ": /action has " + std::to_string(action_dims[0]) +
                         " rows but /timestamps/control " + std::to_string(stamp_dims[0]));
  if (out.rows() == 0) return Status::error(path + ": the episode has no actions");
  for (std::size_t i = 1; i < out.rows(); ++i) {
    if (out.stamps[i] < out.stamps[i - 1])
      return Status::error(path + ": /timestamps/control goes backwards at row " +
                           std::to_string(i));
  }
  for (std::size_t i = 0; i < out.values.size(); ++i) {
    if (!std::isfinite(out.values[i]))
      return Status::error(path + ": /action row " + std::to_string(i / out.width) +
                           " holds a value that is not finite");
  }
  return Status::ok();
}

}  // namespace ace::recorder

#else

namespace ace::recorder {

Status read_action_track(const std::string&, ActionTrack& out) {
  out = ActionTrack{};
  return Status::error("this build has no HDF5 support (install libhdf5-dev and rebuild)");
}

}  // namespace ace::recorder

#endif
