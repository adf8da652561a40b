# The target: little-endian MIPS, as on the ERS-1100's VR4300.
include toolchain/mips-family.mk
$(eval $(call mips_target,mipsel))
