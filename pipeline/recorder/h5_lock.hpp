#pragma once
// Debian's serial HDF5 build is not thread-safe: every call into the library, from the writer
// thread, episode control or an inspector, holds this one lock.

#include <mutex>

namespace ace::recorder {

std::mutex& hdf5_mutex() noexcept;

}  // namespace ace::recorder
