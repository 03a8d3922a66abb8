#include "pipeline/recorder/h5_lock.hpp"

namespace ace::recorder {

std::mutex& hdf5_mutex() noexcept {
  static std::mutex m;
  return m;
}

}  // namespace ace::recorder
