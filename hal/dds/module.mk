# The DDS transport (hal/dds) and what uses it (hal/h1_dds, `ace emu h1`) run on Eclipse Cyclone
# DDS from Debian (cyclonedds-dev, C API). The message types come from the project's IDL files
# (hal/dds/idl/*.idl) through Debian's idlc at build time: idlc writes C, which is compiled as
# C++ (its one C11-only spelling, _Alignof, mapped to alignof) into build/gen/ and the library.
# Built only where the library and idlc are present: host builds after scripts/setup, and the
# ARM64 build from its root's cyclonedds-dev (the Makefile's PKG_CONFIG looks there). Elsewhere
# hal/dds compiles as a stub whose every open fails with a clear message, and the h1_dds
# backend is refused at configure.
DDS_IDLC := $(shell command -v idlc 2>/dev/null)
DDS_FOUND := $(shell $(PKG_CONFIG) --exists CycloneDDS && echo yes)
ifneq ($(and $(DDS_IDLC),$(DDS_FOUND)),)
  LIB_PKGS += CycloneDDS
  CPPFLAGS += -DACE_HAVE_CYCLONEDDS -isystem $(GEN)
  DDS_IDLS := $(wildcard hal/dds/idl/*.idl)
  DDS_STEMS := $(patsubst %.idl,$(GEN)/%,$(DDS_IDLS))
  GEN_SRCS += $(addsuffix .cc,$(DDS_STEMS))
  GEN_HDRS += $(addsuffix .h,$(DDS_STEMS))

  # One idlc run writes the header and the C source of an IDL file (a grouped pattern rule).
  $(GEN)/hal/dds/idl/%.cc $(GEN)/hal/dds/idl/%.h: hal/dds/idl/%.idl
	@mkdir -p $(GEN)/hal/dds/idl
	@echo "  IDLC  $<"
	$(Q)$(DDS_IDLC) -l c -x final -o $(GEN)/hal/dds/idl $<
	$(Q)sed 's/dds_alignof (/alignof (/' $(GEN)/hal/dds/idl/$*.c > $(GEN)/hal/dds/idl/$*.cc
	$(Q)rm -f $(GEN)/hal/dds/idl/$*.c
  .SECONDARY: $(addsuffix .cc,$(DDS_STEMS)) $(addsuffix .h,$(DDS_STEMS))
endif

# The DDS suites run `ace emu h1` as the far end in another process.
$(OUT)/test/dds: | $(OUT)/bin/ace
$(OUT)/test/h1_dds: | $(OUT)/bin/ace

# The independent peer of the interoperability tests (test/dds_interop): a Fast DDS program
# (Debian libfastrtps-dev, fastddsgen) built from the same IDL and test/fixtures/fastdds/.
# Host builds only, and only where Fast DDS and its generator are installed; the tests skip
# with the reason otherwise.
FASTDDSGEN := $(shell command -v fastddsgen 2>/dev/null)
ifeq ($(CROSS),)
  ifneq ($(and $(FASTDDSGEN),$(wildcard /usr/include/fastdds/dds/domain/DomainParticipant.hpp),$(DDS_FOUND)),)
    FASTDDS_GEN := $(GEN)/fastdds
    FASTDDS_SRCS := $(FASTDDS_GEN)/unitree_go.cxx $(FASTDDS_GEN)/unitree_goPubSubTypes.cxx
    $(FASTDDS_GEN)/unitree_go.cxx $(FASTDDS_GEN)/unitree_go.h $(FASTDDS_GEN)/unitree_goPubSubTypes.cxx \
    $(FASTDDS_GEN)/unitree_goPubSubTypes.h &: hal/dds/idl/unitree_go.idl
	@mkdir -p $(FASTDDS_GEN)
	@echo "  FASTDDSGEN $<"
	$(Q)$(FASTDDSGEN) -d $(FASTDDS_GEN) -replace $< >/dev/null
    $(OUT)/peers/fastdds_h1_peer: test/fixtures/fastdds/h1_peer.cpp $(FASTDDS_SRCS)
	@mkdir -p $(dir $@)
	@echo "  LINK  $@"
	$(Q)$(CXX) -std=c++17 -O1 -w -I$(FASTDDS_GEN) $^ -lfastrtps -lfastcdr -pthread -o $@
    $(OUT)/test/dds_interop: | $(OUT)/peers/fastdds_h1_peer $(OUT)/bin/ace
    .SECONDARY: $(FASTDDS_SRCS)

    # The ROS 2 peer (test/fixtures/fastdds/ros_peer.cpp): a ROS 2 subscriber and publisher of
    # ace-rt's ROS topics as rmw_fastrtps would be, built from the standard messages' IDL. Its
    # own source compiles with the project's warnings; fastddsgen's output without them.
    FASTDDS_ROS_GEN := $(GEN)/fastdds_ros
    FASTDDS_ROS_SRCS := $(FASTDDS_ROS_GEN)/ros2_msgs.cxx $(FASTDDS_ROS_GEN)/ros2_msgsPubSubTypes.cxx
    FASTDDS_ROS_OBJS := $(patsubst $(FASTDDS_ROS_GEN)/%.cxx,$(OUT)/peers/fastdds_ros/%.o,$(FASTDDS_ROS_SRCS))
    $(FASTDDS_ROS_GEN)/ros2_msgs.cxx $(FASTDDS_ROS_GEN)/ros2_msgs.h \
    $(FASTDDS_ROS_GEN)/ros2_msgsPubSubTypes.cxx $(FASTDDS_ROS_GEN)/ros2_msgsPubSubTypes.h &: \
        hal/dds/idl/ros2_msgs.idl
	@mkdir -p $(FASTDDS_ROS_GEN)
	@echo "  FASTDDSGEN $<"
	$(Q)$(FASTDDSGEN) -d $(FASTDDS_ROS_GEN) -replace $< >/dev/null
    $(OUT)/peers/fastdds_ros/%.o: $(FASTDDS_ROS_GEN)/%.cxx $(FASTDDS_ROS_GEN)/ros2_msgsPubSubTypes.h
	@mkdir -p $(dir $@)
	@echo "  CXX   $<"
	$(Q)$(CXX) -std=c++17 -O1 -w -I$(FASTDDS_ROS_GEN) -c $< -o $@
    $(OUT)/peers/fastdds_ros_peer: test/fixtures/fastdds/ros_peer.cpp $(FASTDDS_ROS_OBJS)
	@mkdir -p $(dir $@)
	@echo "  LINK  $@"
	$(Q)$(CXX) -std=c++17 -O1 -Wall -Wextra -Wshadow -Werror -isystem $(FASTDDS_ROS_GEN) $^ \
	  -lfastrtps -lfastcdr -pthread -o $@
    $(OUT)/test/dds_interop: | $(OUT)/peers/fastdds_ros_peer
    $(OUT)/bench/bench_ros2_topics: | $(OUT)/peers/fastdds_ros_peer
    .SECONDARY: $(FASTDDS_ROS_SRCS) $(FASTDDS_ROS_OBJS)
  endif
endif
