# gRPC services (Debian libgrpc++-dev, protobuf-compiler-grpc). Code generated from
# pipeline/grpc/proto/*.proto by protoc and grpc_cpp_plugin goes to build/gen/ and into the
# library; the Python messages and stubs for the test client go to build/gen/py/. The ARM64 build
# links the root's libgrpc++ and libprotobuf (the same Debian versions as the host's generators,
# so the generated code fits both). Hosts without the library or the generators compile
# pipeline/grpc/ without it and starting a server fails with a clear message.
GRPC_PROTOC := $(shell command -v protoc 2>/dev/null)
GRPC_CPP_PLUGIN := $(shell command -v grpc_cpp_plugin 2>/dev/null)
ifneq ($(and $(GRPC_PROTOC),$(GRPC_CPP_PLUGIN)),)
    ifeq ($(shell $(PKG_CONFIG) --exists grpc++ protobuf && echo yes),yes)
      LIB_PKGS += grpc++ protobuf
      CPPFLAGS += -DACE_HAVE_GRPC -isystem $(GEN)
      GRPC_PROTOS := $(wildcard pipeline/grpc/proto/*.proto)
      GRPC_STEMS := $(patsubst %.proto,$(GEN)/%,$(GRPC_PROTOS))
      GEN_SRCS += $(addsuffix .pb.cc,$(GRPC_STEMS)) $(addsuffix .grpc.pb.cc,$(GRPC_STEMS))
      GEN_HDRS += $(addsuffix .pb.h,$(GRPC_STEMS)) $(addsuffix .grpc.pb.h,$(GRPC_STEMS))

      # One protoc run writes all four files of a proto (a grouped pattern rule).
      $(GEN)/pipeline/grpc/proto/%.pb.cc $(GEN)/pipeline/grpc/proto/%.pb.h \
      $(GEN)/pipeline/grpc/proto/%.grpc.pb.cc $(GEN)/pipeline/grpc/proto/%.grpc.pb.h: \
          pipeline/grpc/proto/%.proto
	@mkdir -p $(GEN)
	@echo "  PROTOC $<"
	$(Q)$(GRPC_PROTOC) -I. --cpp_out=$(GEN) --grpc_out=$(GEN) \
	    --plugin=protoc-gen-grpc=$(GRPC_CPP_PLUGIN) $<

      # Python messages (and, with grpc_python_plugin, stubs) for test/grpc/client.py.
      GRPC_PY_PLUGIN := $(shell command -v grpc_python_plugin 2>/dev/null)
      GRPC_PY := $(patsubst pipeline/grpc/proto/%.proto,$(GEN)/py/%_pb2.py,$(GRPC_PROTOS))
      $(GEN)/py/%_pb2.py: pipeline/grpc/proto/%.proto
	@mkdir -p $(GEN)/py
	@echo "  PROTOC $< (python)"
	$(Q)$(GRPC_PROTOC) -Ipipeline/grpc/proto --python_out=$(GEN)/py \
	    $(if $(GRPC_PY_PLUGIN),--grpc_python_out=$(GEN)/py \
	    --plugin=protoc-gen-grpc_python=$(GRPC_PY_PLUGIN)) $<
      $(OUT)/test/grpc: | $(GRPC_PY)
      $(OUT)/test/app: | $(GRPC_PY)
      # Kept between runs: make must not delete them as intermediates of the object rules.
      .SECONDARY: $(GEN_SRCS) $(GEN_HDRS) $(GRPC_PY)
    endif
  endif
