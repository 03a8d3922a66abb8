#include <arpa/inet.h>

#include "pipeline/grpc/server.hpp"

namespace ace::grpc_stream {

Status listen_address(const std::string& bind, int port, std::string& out) {
  if (port < 0 || port > 65535) return Status::error("port must be in 0..65535");
  const std::string p = std::to_string(port);
  if (bind == "localhost") {
    out = "localhost:" + p;
    return Status::ok();
  }
  unsigned char buf[16];
  if (inet_pton(AF_INET, bind.c_str(), buf) == 1) {
    out = bind + ":" + p;
    return Status::ok();
  }
  if (inet_pton(AF_INET6, bind.c_str(), buf) == 1) {
    out = "[" + bind + "]:" + p;
    return Status::ok();
  }
  return Status::error("bind address '" + bind + "' is not an IPv4 or IPv6 address (or localhost)");
}

}  // namespace ace::grpc_stream
