# The retargeting benchmark runs NLopt's SLSQP (Debian libnlopt-cxx-dev) on the same objective.
ifeq ($(CROSS),)
BENCH_LDLIBS_bench_retarget += -lnlopt
endif
