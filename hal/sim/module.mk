# Simulated robots: the kinematic backend needs nothing outside; the MuJoCo world, the offscreen
# renderer (EGL surfaceless) and PNG output need libmujoco, Mesa and libpng, which
# the ARM64 sysroot does not have, so they are host-only and compile as stubs that fail with a
# clear message elsewhere. --as-needed keeps binaries that never render free of these libraries.
ifeq ($(CROSS),)
  ifneq ($(wildcard /usr/include/mujoco/mujoco.h),)
    CPPFLAGS += -DACE_HAVE_MUJOCO
    LIB_LDLIBS += -Wl,--as-needed -lmujoco -lEGL -lpng -Wl,--no-as-needed
  endif
endif
