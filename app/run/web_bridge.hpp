#pragma once
// What the operator console (pipeline/web/) shows and does in `ace run`: the run's state as one
// JSON object, built on the console server's thread from atomics, the fault words and the
// control service's status (never from the control loop directly), and the console's buttons
// mapped onto RunControl, the same calls as the keys and the gRPC control service.
//
// The status line and the loop and latency figures are handed over by the thread that prints
// the line (publish_status_line, publish_figures), since Pipeline::format_status() and the
// loops' snapshot readers must stay on one thread.

#include <mutex>
#include <string>

#include "app/run/live_figures.hpp"
#include "app/run/run_control.hpp"
#include "app/run/web_cameras.hpp"
#include "app/run/web_scene.hpp"
#include "firmware_like/clock.hpp"
#include "pipeline/web/web_server.hpp"

namespace ace::app {

class Pipeline;

class WebBridge final : public web::WebHandler {
 public:
  WebBridge(Pipeline& pipeline, RunControl& control);
  // Any thread but the loops' (allocates, locks).
  void publish_status_line(const char* line);
  // The same thread, with Pipeline::sample_live_figures(): what the latency plots show.
  void publish_figures(const LiveFigures& figures);
  // After pipeline.build(), before start(): the 3D view's robot arms, targets and spheres.
  // and the wrist cameras' previews with their landmarks.
  Status enable_scene() {
    cameras_.attach(pipeline_);
    return scene_.attach(pipeline_);
  }
  std::string state_json() override;
  web::WebReply control(const std::string& action, const std::string& argument) override;

 private:
  Pipeline& pipeline_;
  RunControl& control_;
  Nanos started_;
  std::mutex line_mutex_;
  std::string line_;
  LiveFigures figures_;
  WebScene scene_;  // console thread (state_json) once attached
  WebCameras cameras_;
};

}  // namespace ace::app
