# Hand-model inference runs on XNNPACK (Debian libxnnpack-dev and libpthreadpool-dev; neither
# ships a .pc file). Cross builds and hosts without the header compile pipeline/hand/xnn_graph.cpp
# without it: loading a model for inference then fails with a clear message. The decision is made
# here, not with __has_include: Debian's cross compiler also searches the host's /usr/include.
# A native build on the ARM64 board finds the board's own libxnnpack-dev (docs/deploy.md).
ifeq ($(CROSS),)
  ifneq ($(wildcard /usr/include/xnnpack.h),)
    CPPFLAGS += -DACE_HAND_HAVE_XNNPACK=1
    LIB_LDLIBS += -lXNNPACK -lpthreadpool
  endif
endif
# The OpenCV dnn cross-check backend (pipeline/hand/opencv_net.cpp) needs libopencv-dnn-dev;
# without the header it compiles a stub that reports the missing library.
ifeq ($(CROSS),)
  ifeq ($(shell pkg-config --exists opencv4 && echo yes),yes)
    ifneq ($(wildcard /usr/include/opencv4/opencv2/dnn.hpp),)
      CPPFLAGS += $(patsubst -I%,-isystem %,$(shell pkg-config --cflags-only-I opencv4))
      LIB_LDLIBS += -lopencv_dnn -lopencv_core
    endif
  endif
endif
