# Host build (x86-64 or whatever the machine is): development, the CLI, the
# reference and the first of the three test runs.
CXX_host := g++
AR_host := ar
TARGET_FLAGS_host :=
CORE_FLAGS_host :=
LDFLAGS_host :=
SETUP_host := gtest
