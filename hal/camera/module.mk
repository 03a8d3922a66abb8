# The file source (hal/camera/file_source.cpp) and MJPEG decoding use OpenCV's core, imgproc,
# imgcodecs and videoio modules (Debian libopencv-*-dev, in the host build and in the ARM64 root
# alike; HAVE_OPENCV and OPENCV_CFLAGS come from the Makefile). Without OpenCV both compile as
# stubs that fail with a clear message (the V4L2 backend itself needs only kernel headers).
ifeq ($(HAVE_OPENCV),1)
  CPPFLAGS += $(OPENCV_CFLAGS)
  LIB_LDLIBS += -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc -lopencv_core
endif
