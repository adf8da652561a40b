# Settings shared by the two MIPS targets; toolchain/mipsel.mk and
# toolchain/mips.mk instantiate them with $(eval $(call mips_target,ARCH)).
#
# The VR4300 implements MIPS III; Debian's cross libc is MIPS32r2. MIPS II is
# the common subset of both, so everything is compiled -march=mips2 and tuned
# for the VR4300 (the same code GCC gives for -march=vr4300 -mabi=32), and
# linked statically so that qemu runs and instruction counts repeat exactly.
# The core is non-PIC without abicalls, the way a ROM image is built, and
# does not trap on division by zero (it checks every divisor itself; GCC's
# TEQ would be dead code). The code around it (tests, GoogleTest, libstdc++)
# keeps the ABI's abicalls: GoogleTest built -mno-abicalls crashes in static
# glibc. The core calls nothing outside itself (check-core), so the two kinds
# of code meet only where abicalls code calls into the core, which works;
# the linker's warning about the mix is turned off.
define mips_target
CXX_$(1) := $(1)-linux-gnu-g++
AR_$(1) := $(1)-linux-gnu-ar
TARGET_FLAGS_$(1) := -march=mips2 -mtune=vr4300
CORE_FLAGS_$(1) := -mno-abicalls -fno-pic -mno-check-zero-division
LDFLAGS_$(1) := -static -Wl,--no-warn-mismatch
SETUP_$(1) := cross
endef
