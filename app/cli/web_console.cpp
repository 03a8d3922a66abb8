#include "app/cli/web_console.hpp"

#include <unistd.h>

#include "firmware_like/data_path.hpp"

namespace ace::cmd {

Status start_console(const std::string& address, bool remote, const std::string& token,
                     app::WebBridge& bridge, web::WebServer& server) {
  web::WebOptions o;
  if (Status s = web::parse_web_address(address, o); !s) return s;
  o.remote = remote;
  o.token = token;
  o.root = resolve_data_path("app/web");
  if (access((o.root + "/index.html").c_str(), R_OK) != 0) {
    return Status::error("--web: the console's page is missing (" + o.root +
                         "/index.html; run from the checkout or make install)");
  }
  if (Status s = server.start(o, bridge); !s) return Status::error("--web: " + s.message());
  return Status::ok();
}

}  // namespace ace::cmd
