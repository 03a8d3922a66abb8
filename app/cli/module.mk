# `ace hand --show` (app/cli/hand_window.cpp) opens a window through OpenCV's highgui
# (Debian libopencv-highgui-dev, built on Qt 5; host and ARM64 root alike). It is linked
# --as-needed, so only binaries that use the window load Qt; without the header the window
# compiles as a stub that reports the missing library.
ifeq ($(HAVE_OPENCV),1)
  ifneq ($(wildcard $(OPENCV_INCDIR)/opencv2/highgui.hpp),)
    CPPFLAGS += -DACE_HAVE_HIGHGUI=1
    LIB_LDLIBS += -Wl,--push-state,--as-needed -lopencv_highgui -Wl,--pop-state
  endif
endif
