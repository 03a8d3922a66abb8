# The file source (hal/camera/file_source.cpp) and MJPEG decoding use OpenCV's core, imgproc,
# imgcodecs and videoio modules (Debian libopencv-dev). OpenCV is not in the ARM64 sysroot, so
# they are built only when pkg-config finds opencv4 for a host build; otherwise both compile as
# stubs that fail with a clear message (the V4L2 backend itself needs only kernel headers).
ifeq ($(CROSS),)
  ifeq ($(shell pkg-config --exists opencv4 && echo yes),yes)
    CPPFLAGS += $(patsubst -I%,-isystem %,$(shell pkg-config --cflags-only-I opencv4))
    LIB_LDLIBS += -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc -lopencv_core
  endif
endif
