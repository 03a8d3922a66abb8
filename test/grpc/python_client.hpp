#pragma once
// Running the real Python gRPC client (test/grpc/client.py) from a test: finding an interpreter
// that has grpcio, and running a command with its output captured.

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ace::grpc_test {

// Debian's interpreter first: a python3 earlier on PATH (pyenv, venv) may lack grpcio.
// Empty when none has it.
inline std::string python_with_grpc() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    const std::string probe = std::string(py) + " -c 'import grpc' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return py;
  }
  return {};
}

// Runs command through the shell, appends its stdout and stderr to output; pclose's status.
inline int run_command(const std::string& command, std::string& output) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) output += buf;
  return pclose(p);
}

}  // namespace ace::grpc_test
