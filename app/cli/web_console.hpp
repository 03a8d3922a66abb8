#pragma once
// The operator console's server for the commands that serve it (`ace run --web`,
// `ace rehearse --web`): the address parsed, loopback unless `remote` (which then needs a
// token), the page from ace's data (the checkout or the installed tree).

#include <string>

#include "app/run/web_bridge.hpp"
#include "firmware_like/status.hpp"
#include "pipeline/web/web_server.hpp"

namespace ace::cmd {

Status start_console(const std::string& address, bool remote, const std::string& token,
                     app::WebBridge& bridge, web::WebServer& server);

}  // namespace ace::cmd
