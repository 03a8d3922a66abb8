# Hand-model inference runs on XNNPACK (Debian libxnnpack-dev and libpthreadpool-dev; neither
# ships a .pc file). Cross builds and hosts without the header compile pipeline/hand/xnn_graph.cpp
# without it: loading a model for inference then fails with a clear message.
ifeq ($(CROSS),)
  ifneq ($(wildcard /usr/include/xnnpack.h),)
    LIB_LDLIBS += -lXNNPACK -lpthreadpool
  endif
endif
