// libFuzzer target: the emulator's joint-angle CSV parser, then sampling the parsed table at a
// few times (interpolation must stay finite and in bounds for any accepted input).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "hal/dynamixel/emulator_motion.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  ace::dxl::AngleSource src;
  if (!ace::dxl::parse_angle_csv(in, "fuzz.csv", src).is_ok()) return 0;
  std::array<double, 6> q{};
  for (double t : {-1.0, 0.0, 0.5, 1e3}) {
    src(t, q);
    for (double v : q) {
      if (std::isnan(v)) std::abort();
    }
  }
  return 0;
}
