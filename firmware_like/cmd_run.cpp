// `ace run` (placeholder until the executive demo lands in this file).
#include "firmware_like/commands.hpp"

namespace ace::cmd {
int run(int, char**, int) { return 0; }
}  // namespace ace::cmd
