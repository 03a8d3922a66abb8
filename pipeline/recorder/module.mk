# Demonstration recording writes HDF5 through the C API of Debian's libhdf5-dev (serial build;
# its pkg-config name is hdf5-serial, the plain `hdf5` alias is an update-alternatives link).
# The ARM64 build finds the same .pc file in its root (PKG_CONFIG). Without the library the
# recorder compiles without it: opening or inspecting an episode then fails with a clear message.
ifneq ($(shell $(PKG_CONFIG) --exists hdf5-serial && echo yes),)
  LIB_PKGS += hdf5-serial
endif

# JPEG frames use OpenCV's imgcodecs; without it an episode asking for JPEG frames is refused
# with a clear message and raw frames still work.
ifeq ($(HAVE_OPENCV),1)
  CPPFLAGS += $(OPENCV_CFLAGS)
  LIB_LDLIBS += -lopencv_imgcodecs -lopencv_imgproc -lopencv_core
endif

# `ace episode check` decodes every stored JPEG frame strictly with libjpeg itself (Debian
# libjpeg62-turbo-dev, on the host and in the ARM64 root), so that warnings about damaged data count.
ifneq ($(wildcard $(TARGET_INCDIR)/jpeglib.h),)
  CPPFLAGS += -DACE_RECORDER_HAVE_LIBJPEG=1
  LIB_LDLIBS += -ljpeg
endif
