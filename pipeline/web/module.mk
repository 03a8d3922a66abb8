# The operator console's HTTP/WebSocket server: Boost.Beast (header-only, Debian libboost-dev,
# a host package and in the ARM64 root). docs/console.md says why Beast. A build without its
# headers compiles pipeline/web/ without the server, and starting it fails with a clear message.
ifneq ($(wildcard $(TARGET_INCDIR)/boost/beast.hpp),)
  CPPFLAGS += -DACE_HAVE_WEB
endif
