# The target: little-endian MIPS, as on the ERS-1100's VR4300.
include toolchain/mips-family.mk
$(eval $(call mips_target,mipsel))
# The core's call graph with each function's frame (FILE.ci beside each
# object): toolchain/memory-report bounds the stack of process_frame from it.
CORE_FLAGS_mipsel += -fcallgraph-info=su
