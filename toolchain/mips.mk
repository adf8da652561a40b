# A check target: big-endian MIPS, the same code with the other byte order, so
# that no endianness assumption survives (the VR4300 runs either way).
include toolchain/mips-family.mk
$(eval $(call mips_target,mips))
