# Simulated robots: the kinematic backend needs nothing outside; the MuJoCo world, the offscreen
# renderer (EGL surfaceless) and PNG output need libmujoco, Mesa and libpng (host: Debian's
# packages; ARM64: the same packages in the root scripts/arm64-sysroot makes). Without the MuJoCo
# header they compile as stubs that fail with a clear message. --as-needed keeps binaries that
# never render free of these libraries.
ifneq ($(wildcard $(TARGET_INCDIR)/mujoco/mujoco.h),)
  CPPFLAGS += -DACE_HAVE_MUJOCO
  LIB_LDLIBS += -Wl,--as-needed -lmujoco -lEGL -lpng -Wl,--no-as-needed
endif
