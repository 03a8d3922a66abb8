# Arm IK: the ik benchmark runs KDL's ChainIkSolverPos_LMA side by side (orocos-kdl, host only).
BENCH_LDLIBS_bench_ik += -lorocos-kdl
