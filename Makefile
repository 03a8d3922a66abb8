# ace-rt build. Plain GNU Make, everything out of tree under build/.
#
#   make                      build the library, the `ace` binary and every test suite
#   make test                 build and run every CppUTest suite (last line: "N passed, M failed")
#   make bench                run the benchmarks; each appends JSON lines to build/bench/results.jsonl
#   make asan | make tsan     the test suite under ASan+UBSan / under TSan
#   make CROSS=aarch64-linux-gnu- test
#                             cross-build for the ARM64 board and run the tests under qemu-aarch64
#   make format | format-check
#   make install PREFIX=/usr/local [DESTDIR=stage]
#                             the binary, robot files, configs, hand models and docs
#   make deb [CROSS=aarch64-linux-gnu-]
#                             the Debian package ace-rt_<version>_<arch>.deb in <variant>/deb/
#   make deb-test [CROSS=…]   lintian, its contents, and ace run from a dpkg --root install
#
# Variants live side by side: build/ (host release), build/asan, build/tsan, build/aarch64.

CROSS ?=
SAN ?=
V ?= 0

ifeq ($(V),0)
  Q := @
else
  Q :=
endif

# The ASan variant is built with Debian's clang and libFuzzer's coverage instrumentation, so one
# build serves both the sanitized test suites and the fuzz targets.
ifeq ($(SAN),fuzz)
  override SAN := asan
endif
ifeq ($(SAN),asan)
  CXX := clang++
else
  CXX := $(CROSS)g++
endif
AR := $(CROSS)ar

ifneq ($(CROSS),)
  TRIPLE := $(patsubst %-,%,$(CROSS))
  ifeq ($(TRIPLE),aarch64-linux-gnu)
    VARIANT := aarch64
  else
    $(error unsupported CROSS=$(CROSS); the supported target is aarch64-linux-gnu-)
  endif
  # Target libraries come from a private ARM64 root of Debian arm64 packages with every
  # dependency resolved (scripts/arm64-sysroot, made by scripts/setup); the C library and C++
  # standard headers come with the cross compiler, the runtime (libc6, libstdc++6) from the root.
  SYSROOT ?= /opt/ace-rt/arm64-root
  TARGET_LIBDIR := $(SYSROOT)/usr/lib/$(TRIPLE)
  TARGET_INCDIR := $(SYSROOT)/usr/include
  # The emulated loader and every library it loads come from the root, as on a Debian board.
  EMU ?= qemu-aarch64-static -L $(SYSROOT)
  CPPUTEST_CFLAGS :=
  CPPUTEST_LIBS := $(TARGET_LIBDIR)/libCppUTest.a $(TARGET_LIBDIR)/libCppUTestExt.a
  PKG_CONFIG := PKG_CONFIG_SYSROOT_DIR=$(SYSROOT) \
    PKG_CONFIG_LIBDIR=$(TARGET_LIBDIR)/pkgconfig:$(SYSROOT)/usr/share/pkgconfig pkg-config
  # Tests read this to run a frame subset where a whole video under the emulator would take
  # minutes (each such test says so).
  export ACE_EMULATED := qemu-aarch64
  # bench_footprint starts the ARM64 `ace` through the emulator (an emulated process cannot
  # exec an ARM64 binary itself: no binfmt handler is registered on the build machine).
  export ACE_EMU := $(EMU)
  # Mesa's llvmpipe JIT crashes under qemu-user (SIGSEGV in SimRenderer.WritesAPng); softpipe,
  # from the same driver package, interprets instead. On a board llvmpipe (or the GPU) is used.
  export GALLIUM_DRIVER ?= softpipe
  # Qt does not find its plugins in the root by itself under qemu-user (`ace hand --show` on the
  # offscreen platform): name the folder.
  export QT_PLUGIN_PATH ?= $(SYSROOT)/usr/lib/$(TRIPLE)/qt5/plugins
else
  VARIANT := $(if $(SAN),$(SAN),release)
  EMU ?=
  CPPUTEST_CFLAGS := $(shell pkg-config --cflags cpputest 2>/dev/null)
  # Under clang's ASan, CppUTest's own leak detector would clash with the sanitizer's operator
  # new; LeakSanitizer reports leaks there instead.
  ifeq ($(SAN),asan)
    CPPUTEST_CFLAGS += -DCPPUTEST_MEM_LEAK_DETECTION_DISABLED
  endif
  CPPUTEST_LIBS := $(shell pkg-config --libs cpputest 2>/dev/null || echo -lCppUTest -lCppUTestExt)
  TARGET_INCDIR := /usr/include
  PKG_CONFIG := pkg-config
endif

ifeq ($(VARIANT),release)
  OUT := build
else
  OUT := build/$(VARIANT)
endif

SAN_FLAGS_asan := -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined \
  -fno-omit-frame-pointer
SAN_FLAGS_tsan := -fsanitize=thread -fno-omit-frame-pointer
# gcc warns that TSan cannot see std::atomic_thread_fence, which Boost.Asio's handlers use (the web
# console); the fence is Boost's, not ours.
TSAN_WARN := -Wno-tsan
ifneq ($(SAN),)
  ifeq ($(SAN_FLAGS_$(SAN)),)
    $(error unknown SAN=$(SAN); use asan or tsan)
  endif
endif
SAN_FLAGS := $(SAN_FLAGS_$(SAN))
# scripts/run-tests re-runs a failed test once on its own under a sanitizer (as under the
# emulator): there the real-time tests run several times slower than they were written for.
ifneq ($(SAN),)
  export ACE_SANITIZER := $(SAN)
endif
# Libraries from Debian are not built with the sanitizers; test/lsan.supp and test/tsan.supp
# list what they report of their own, nothing of ours.
ifeq ($(SAN),asan)
  export LSAN_OPTIONS ?= suppressions=$(CURDIR)/test/lsan.supp print_suppressions=0
endif
ifeq ($(SAN),tsan)
  export TSAN_OPTIONS ?= suppressions=$(CURDIR)/test/tsan.supp ignore_noninstrumented_modules=1 \
    second_deadlock_stack=1
  # TSan inside the emulated (TCG) VM runs the device timing of the vm_* suites far too slowly;
  # those suites run in the release and ASan variants.
  export ACE_NO_VM ?= 1
  export ACE_NO_VM_REASON ?= under TSan the emulated VM is too slow for the devices' timing; \
    the release and ASan variants run these suites
endif

# Sanitized variants build at -O1: they exist to find bugs, and build in about half the time.
ifeq ($(SAN),)
  OPT ?= -O2
else
  OPT ?= -O1
endif
# Debug information: full for the host release build (the one that is debugged); line tables only
# for the sanitizer and cross variants, which need file:line in reports and build much faster so.
ifeq ($(SAN)$(CROSS),)
  DEBUG ?= -g
else
  DEBUG ?= -g1
endif
WARN := -Wall -Wextra -Werror -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
CPPFLAGS := -I. -isystem /usr/include/eigen3 -DEIGEN_MPL2_ONLY -D_GNU_SOURCE
CXXFLAGS := -std=c++20 $(OPT) $(DEBUG) $(WARN) $(if $(filter tsan,$(SAN)),$(TSAN_WARN)) -fno-plt -pthread $(SAN_FLAGS) -MMD -MP
LDFLAGS := -pthread $(SAN_FLAGS)
ifneq ($(CROSS),)
  # The root's headers after the project's own: -isystem keeps their warnings out of -Werror.
  CPPFLAGS += -isystem $(TARGET_INCDIR)/$(TRIPLE) -isystem $(TARGET_INCDIR)
  # Some Debian libraries live in /usr/lib itself (armadillo, hdf4-alt, ogdi: GDAL, under OpenCV).
  LDFLAGS += -L$(TARGET_LIBDIR) -Wl,-rpath-link,$(TARGET_LIBDIR) -Wl,-rpath-link,$(SYSROOT)/usr/lib
endif
LDLIBS := -ldl

# ---- sources ---------------------------------------------------------------------------------
LIB_DIRS := firmware_like robots hal pipeline calib app

# Each area may carry a module.mk fragment that names what it needs from outside:
#   LIB_PKGS += <pkg-config names>      compile flags for every object, libs for every binary
#   LIB_LDLIBS += -l...                 raw libraries (no .pc file) for every binary
#   TEST_LDLIBS_<suite> += ...          extra libraries for one test suite
#   BENCH_LDLIBS_<bench> += ...         extra libraries for one benchmark (peers such as KDL)
#   BENCH_CPPFLAGS += ...               extra compile flags for benchmark objects
#   GEN_SRCS += $(GEN)/<path>.cc        generated sources (the fragment adds the rule that makes
#   GEN_HDRS += $(GEN)/<path>.h         them); their objects join the library, and every object
#                                       waits for the generated headers (order-only)
LIB_PKGS :=
LIB_LDLIBS :=
# What the variant's headers offer, for the module.mk files: the same decision for the host and
# the ARM64 root (TARGET_INCDIR, PKG_CONFIG). OpenCV: the host's libopencv-dev has a .pc file; the
# root holds only the module packages the project uses, whose headers say the same.
OPENCV_INCDIR := $(TARGET_INCDIR)/opencv4
ifneq ($(wildcard $(OPENCV_INCDIR)/opencv2/core.hpp),)
  HAVE_OPENCV := 1
  OPENCV_CFLAGS := -isystem $(OPENCV_INCDIR) \
    $(if $(and $(TRIPLE),$(wildcard $(TARGET_INCDIR)/$(TRIPLE)/opencv4)),-isystem $(TARGET_INCDIR)/$(TRIPLE)/opencv4)
else
  HAVE_OPENCV :=
endif
BENCH_CPPFLAGS :=
GEN := build/gen
GEN_SRCS :=
GEN_HDRS :=
include $(sort $(shell find $(LIB_DIRS) test -name module.mk 2>/dev/null))

ifneq ($(strip $(LIB_PKGS)),)
  PKG_CFLAGS := $(shell $(PKG_CONFIG) --cflags $(LIB_PKGS))
  PKG_LIBS := $(shell $(PKG_CONFIG) --libs $(LIB_PKGS))
endif
CPPFLAGS += $(PKG_CFLAGS)
LDLIBS := $(PKG_LIBS) $(LIB_LDLIBS) $(LDLIBS)
# The allocation guard replaces malloc and friends; it is linked as an object into every binary
# so the interposition never depends on archive member order.
ALLOC_SRC := firmware_like/alloc_guard.cpp
MAIN_SRC := app/cli/main.cpp
LIB_SRCS := $(filter-out $(ALLOC_SRC) $(MAIN_SRC),$(shell find $(LIB_DIRS) -name '*.cpp' 2>/dev/null | sort))

obj = $(patsubst %.cpp,$(OUT)/obj/%.o,$(1))

# The library builds as unity units: up to LIB_UNITY_MAX sources of one folder per translation
# unit, which roughly halves a clean build (the Eigen, OpenCV and gRPC headers are parsed once
# per unit, not once per file). Incremental builds recompile a whole unit; `UNITY=0` builds file
# by file. Files whose local names or system headers clash with their neighbours build alone.
UNITY ?= 1
LIB_UNITY_MAX ?= 8
LIB_ALONE := app/cli/cmd_%.cpp hal/serial/termios2_rate.cpp
ifeq ($(UNITY),1)
  LIB_UNITY_SRCS := $(shell scripts/unity-groups $(OUT)/libunity $(LIB_UNITY_MAX) \
    $(filter-out $(LIB_ALONE),$(LIB_SRCS)))
  LIB_OBJS := $(patsubst $(OUT)/libunity/%.cpp,$(OUT)/obj/libunity/%.o,$(LIB_UNITY_SRCS)) \
    $(call obj,$(filter $(LIB_ALONE),$(LIB_SRCS)))
else
  LIB_OBJS := $(call obj,$(LIB_SRCS))
endif
GEN_OBJS := $(patsubst $(GEN)/%.cc,$(OUT)/obj/gen/%.o,$(GEN_SRCS))
LIB_OBJS += $(GEN_OBJS)
ALLOC_OBJ := $(call obj,$(ALLOC_SRC))
LIBACE := $(OUT)/lib/libace.a
ACE_BIN := $(OUT)/bin/ace

# Test suites: every folder test/<suite>/ except the shared and non-suite folders (test/browser
# holds the console's node scripts, run by test/app/run_browser_test).
NON_SUITES := common bench fuzz fixtures data browser
TEST_SUITES := $(filter-out $(NON_SUITES),$(notdir $(patsubst %/,%,$(wildcard test/*/))))
TEST_COMMON_OBJS := $(call obj,$(wildcard test/common/*.cpp))
TEST_BINS := $(addprefix $(OUT)/test/,$(TEST_SUITES))

FUZZ_SRCS := $(wildcard test/fuzz/*_fuzz.cpp)
FUZZ_BINS := $(patsubst test/fuzz/%.cpp,$(OUT)/fuzz/%,$(FUZZ_SRCS))
FUZZ_SECONDS ?= 20

BENCH_SRCS := $(wildcard test/bench/*.cpp)
# A benchmark is a test/bench/ file that defines main(); the others are shared helpers.
BENCH_MAINS := $(sort $(shell grep -l '^int main' $(BENCH_SRCS) /dev/null 2>/dev/null))
BENCH_COMMON_OBJS := $(call obj,$(filter-out $(BENCH_MAINS),$(BENCH_SRCS)))
BENCH_BINS := $(patsubst test/bench/%.cpp,$(OUT)/bench/%,$(BENCH_MAINS))

# ---- rules -----------------------------------------------------------------------------------
.PHONY: all lib tests test check-layers install deb deb-test bench asan tsan fuzz fuzz-run format format-check clean help
.DEFAULT_GOAL := all

all: $(ACE_BIN) $(TEST_BINS)

# The console's 3D view library (three.js from npm: scripts/web-vendor, installed by
# scripts/setup with npm ci) is copied next to the page, so the server serves it from its own
# folder (app/web/vendor/, never fetched from the internet) and `make install` carries it. Without
# the npm folder the page says the 3D view is unavailable. Only the binary depends on it, since
# every variant (release, sanitizers, ARM64) serves the same page.
WEB_VENDOR_SRC := scripts/web-vendor/node_modules/three
ifneq ($(wildcard $(WEB_VENDOR_SRC)/package.json),)
WEB_VENDOR := app/web/vendor/three.module.js app/web/vendor/three.core.js app/web/vendor/three.LICENSE
app/web/vendor/three.%.js: $(WEB_VENDOR_SRC)/build/three.%.js
	@mkdir -p $(dir $@)
	@echo "  COPY  $@"
	$(Q)cp $< $@
app/web/vendor/three.LICENSE: $(WEB_VENDOR_SRC)/LICENSE
	@mkdir -p $(dir $@)
	$(Q)cp $< $@
endif
.PHONY: web-vendor
web-vendor: $(WEB_VENDOR)
lib: $(LIBACE)
tests: $(TEST_BINS)

$(OUT)/obj/%.o: %.cpp | $(GEN_HDRS)
	@mkdir -p $(dir $@)
	@echo "  CXX   $<"
	$(Q)$(CXX) $(CPPFLAGS) $(CXXFLAGS) $(EXTRA_CXXFLAGS_$(firstword $(subst /, ,$<))) -c $< -o $@

# gcc warns when a unity unit's type uses another source's anonymous-namespace type; the files
# compile alone without it, so the warning says nothing about the code.
ifneq ($(CXX),clang++)
  UNITY_CXXFLAGS := -Wno-subobject-linkage
endif
$(OUT)/obj/libunity/%.o: $(OUT)/libunity/%.cpp | $(GEN_HDRS)
	@mkdir -p $(dir $@)
	@echo "  CXX   $(patsubst $(OUT)/libunity/%/,%,$(dir $<)) (unity $(notdir $<))"
	$(Q)$(CXX) $(CPPFLAGS) $(CXXFLAGS) $(UNITY_CXXFLAGS) -c $< -o $@

# Generated code is not held to the project's warning set.
$(OUT)/obj/gen/%.o: $(GEN)/%.cc | $(GEN_HDRS)
	@mkdir -p $(dir $@)
	@echo "  CXX   $<"
	$(Q)$(CXX) $(CPPFLAGS) $(filter-out -Werror -Wshadow,$(CXXFLAGS)) -w -c $< -o $@

# Test sources see CppUTest's headers; nothing else does.
$(OUT)/obj/test/%.o: CPPFLAGS += $(CPPUTEST_CFLAGS)
$(OUT)/obj/testunity/%.o: $(OUT)/testunity/%.cpp | $(GEN_HDRS)
	@mkdir -p $(dir $@)
	@echo "  CXX   $(patsubst $(OUT)/testunity/%/,%,$(dir $<)) (unity $(notdir $<))"
	$(Q)$(CXX) $(CPPFLAGS) $(CPPUTEST_CFLAGS) $(CXXFLAGS) $(UNITY_CXXFLAGS) -c $< -o $@
# Benchmarks compare against peers (boost::lockfree) whose headers are host-only.
$(OUT)/obj/test/bench/%.o: CPPFLAGS += -DACE_BENCH $(BENCH_CPPFLAGS)

$(LIBACE): $(LIB_OBJS)
	@mkdir -p $(dir $@)
	@echo "  AR    $@"
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(ACE_BIN): $(call obj,$(MAIN_SRC)) $(ALLOC_OBJ) $(LIBACE) | $(WEB_VENDOR)
	@mkdir -p $(dir $@)
	@echo "  LINK  $@"
	$(Q)$(CXX) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# Test suites build as unity units too, up to TEST_UNITY_MAX files of one suite each.
TEST_UNITY_MAX ?= 8
ifeq ($(UNITY),1)
  suite_objs = $(patsubst $(OUT)/testunity/%.cpp,$(OUT)/obj/testunity/%.o,$(shell \
    scripts/unity-groups --tests $(OUT)/testunity $(TEST_UNITY_MAX) \
    $(sort $(wildcard test/$(1)/*.cpp))))
else
  suite_objs = $(call obj,$(wildcard test/$(1)/*.cpp))
endif

define suite_rule
$(OUT)/test/$(1): $(call suite_objs,$(1)) $(TEST_COMMON_OBJS) $(ALLOC_OBJ) $(LIBACE)
	@mkdir -p $$(dir $$@)
	@echo "  LINK  $$@"
	$(Q)$(CXX) $(LDFLAGS) -o $$@ $$^ $(CPPUTEST_LIBS) $(TEST_LDLIBS_$(1)) $(LDLIBS)
endef
$(foreach s,$(TEST_SUITES),$(eval $(call suite_rule,$(s))))

$(OUT)/bench/%: $(OUT)/obj/test/bench/%.o $(BENCH_COMMON_OBJS) $(ALLOC_OBJ) $(LIBACE)
	@mkdir -p $(dir $@)
	@echo "  LINK  $@"
	$(Q)$(CXX) $(LDFLAGS) -o $@ $^ $(BENCH_LDLIBS_$*) $(LDLIBS)

# The floors are checked first: an include that points up fails the test run with its file:line.
check-layers:
	$(Q)scripts/check-layers

test: $(TEST_BINS) $(ACE_BIN) check-layers
	@EMU="$(EMU)" scripts/run-tests $(TEST_BINS)

# The binary with its data (robot files, configs, hand models) and docs, found from any directory.
PREFIX ?= /usr/local
DESTDIR ?=
install: $(ACE_BIN)
	$(Q)scripts/install --prefix "$(PREFIX)" $(if $(DESTDIR),--destdir "$(DESTDIR)") --binary $(ACE_BIN)

# The Debian package of this variant: $(OUT)/deb/ace-rt_<version>_<arch>.deb (scripts/package/).
DEB_ARCH := $(if $(CROSS),arm64,$(shell dpkg --print-architecture 2>/dev/null || echo amd64))
deb: $(ACE_BIN)
	$(Q)rm -f $(OUT)/deb/ace-rt_*_$(DEB_ARCH).deb
	$(Q)scripts/package/build-deb --binary $(ACE_BIN) --arch $(DEB_ARCH) --out $(OUT)/deb \
	  $(if $(CROSS),--sysroot $(SYSROOT))

# lintian, the package's contents, and `ace run --duration 3` from a dpkg --root install of it
# (under qemu-aarch64 in a copy of the ARM64 root for CROSS); last line "N passed, M failed".
deb-test: deb
	$(Q)scripts/package/test-deb --sysroot $(or $(SYSROOT),/opt/ace-rt/arm64-root) \
	  $(OUT)/deb/ace-rt_*_$(DEB_ARCH).deb

bench: $(BENCH_BINS)
	@mkdir -p build/bench
	@EMU="$(EMU)" scripts/run-benches $(BENCH_BINS)

$(OUT)/fuzz/%: $(OUT)/obj/test/fuzz/%.o $(ALLOC_OBJ) $(LIBACE)
	@mkdir -p $(dir $@)
	@echo "  LINK  $@"
	$(Q)$(CXX) $(LDFLAGS) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

# Each fuzz target runs for FUZZ_SECONDS from its seed corpus test/fuzz/corpus/<target>/; the
# targets link against the ASan variant's objects (build/asan/).
fuzz:
	$(Q)$(MAKE) --no-print-directory SAN=asan fuzz-run

fuzz-run: $(FUZZ_BINS)
	@FUZZ_SECONDS=$(FUZZ_SECONDS) scripts/run-fuzz $(FUZZ_BINS)

asan:
	$(Q)$(MAKE) --no-print-directory SAN=asan test

tsan:
	$(Q)$(MAKE) --no-print-directory SAN=tsan test

FORMAT_FILES = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)
format:
	$(Q)clang-format -i $(FORMAT_FILES)

format-check:
	$(Q)clang-format --dry-run --Werror $(FORMAT_FILES) && echo "format: clean"

clean:
	rm -rf build/obj build/libunity build/testunity build/lib build/bin build/test build/asan build/tsan build/aarch64

help:
	@sed -n '1,19p' Makefile

-include $(shell find $(OUT)/obj -name '*.d' 2>/dev/null)
