#include "hal/robot/robot_error.hpp"

#include <cstddef>

namespace ace::robot {

namespace {
struct ErrorInfo {
  const char* name;
  const char* message;
};
constexpr ErrorInfo kErrorInfos[] = {
#define ACE_ROBOT_ERROR_INFO(id, name, message) {name, message},
    ACE_ROBOT_ERRORS(ACE_ROBOT_ERROR_INFO)
#undef ACE_ROBOT_ERROR_INFO
};
static_assert(sizeof(kErrorInfos) / sizeof(kErrorInfos[0]) ==
              static_cast<std::size_t>(RobotError::Count));

const ErrorInfo& info(RobotError e) noexcept {
  const auto i = static_cast<std::size_t>(e);
  return i < static_cast<std::size_t>(RobotError::Count) ? kErrorInfos[i] : kErrorInfos[0];
}
}  // namespace

const char* robot_error_name(RobotError e) noexcept {
  return info(e).name;
}
const char* robot_error_message(RobotError e) noexcept {
  return info(e).message;
}

}  // namespace ace::robot
