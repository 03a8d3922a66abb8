#pragma once
// A scratch folder under /tmp, removed with everything in it when the test ends.

#include <stdlib.h>

#include <filesystem>
#include <string>

namespace ace::dxl::test {

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/ace-dxl-test-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

}  // namespace ace::dxl::test
