# Hand-model inference runs on XNNPACK (Debian libxnnpack-dev and libpthreadpool-dev; neither
# ships a .pc file): the host's x86 kernels, or in the ARM64 build the root's arm64 library with
# its NEON kernels (test/hand/arm64_agreement_test.cpp compares the two). Hosts without the
# header compile pipeline/hand/xnn_graph.cpp without it: loading a model for inference then
# fails with a clear message. The decision is made here from the variant's own headers
# (TARGET_INCDIR), not with __has_include: Debian's cross compiler also searches the host's
# /usr/include.
ifneq ($(wildcard $(TARGET_INCDIR)/xnnpack.h),)
  CPPFLAGS += -DACE_HAND_HAVE_XNNPACK=1
  LIB_LDLIBS += -lXNNPACK -lpthreadpool
endif
# The OpenCV dnn cross-check backend (pipeline/hand/opencv_net.cpp) needs libopencv-dnn-dev;
# without the header it compiles a stub that reports the missing library.
ifeq ($(HAVE_OPENCV),1)
  ifneq ($(wildcard $(OPENCV_INCDIR)/opencv2/dnn.hpp),)
    CPPFLAGS += $(OPENCV_CFLAGS)
    LIB_LDLIBS += -lopencv_dnn -lopencv_core
  endif
endif
