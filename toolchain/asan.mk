# The host build again under AddressSanitizer and UndefinedBehaviorSanitizer,
# every finding fatal: the test suite's fourth run (`make test`, `make asan`).
# The core is instrumented too: that is the point.
SANITIZE := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g
CXX_asan := g++
AR_asan := ar
TARGET_FLAGS_asan := $(SANITIZE)
CORE_FLAGS_asan :=
LDFLAGS_asan := $(SANITIZE)
SETUP_asan := gtest
