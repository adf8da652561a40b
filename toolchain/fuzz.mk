# The fuzz targets' build (tests/fuzz/, make fuzz; docs/reliability.md):
# clang's libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer, every
# finding fatal. The core, the reference and the host parsers are instrumented
# for coverage (fuzzer-no-link); only the targets link libFuzzer's main.
# clang's -Wconversion also warns on sign changes, which g++'s does not in
# C++: turned off so that the two compilers hold the code to the same rules.
FUZZ_SANITIZE := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g
CXX_fuzz := clang++
AR_fuzz := ar
TARGET_FLAGS_fuzz := $(FUZZ_SANITIZE) -fsanitize=fuzzer-no-link
WARN_FLAGS_fuzz := -Wno-sign-conversion
# g++'s guard against loops turned into memset calls (check-core holds the
# real core to it) is not a clang option.
CORE_DROP_fuzz := -fno-tree-loop-distribute-patterns
CORE_FLAGS_fuzz :=
LDFLAGS_fuzz := $(FUZZ_SANITIZE) -fsanitize=fuzzer
SETUP_fuzz := fuzz
