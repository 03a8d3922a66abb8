#pragma once
// The `ace` subcommands. Each takes the whole argv and the index of its first own argument.

namespace ace::cmd {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv, int first);
};

int run(int argc, char** argv, int first);
int emu(int argc, char** argv, int first);
int calib(int argc, char** argv, int first);
int robot(int argc, char** argv, int first);

}  // namespace ace::cmd
