#pragma once
// Pseudo-terminal master for device emulators and tests: the far end of the wire that a
// SerialPort opens by the slave's path.

#include <string>

#include "firmware_like/status.hpp"

namespace ace::serial {

class PtyMaster {
 public:
  PtyMaster() = default;
  ~PtyMaster();
  PtyMaster(const PtyMaster&) = delete;
  PtyMaster& operator=(const PtyMaster&) = delete;

  // Opens a new master in raw mode. The master keeps one slave descriptor of its own open so the
  // master never sees a hang-up while no client has the slave open.
  Status open();
  void close();
  bool is_open() const { return master_ >= 0; }
  int fd() const { return master_; }
  const std::string& slave_path() const { return slave_path_; }

 private:
  int master_ = -1;
  int own_slave_ = -1;
  std::string slave_path_;
};

}  // namespace ace::serial
