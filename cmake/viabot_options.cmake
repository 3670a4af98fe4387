# Compiler flags shared by every viabot target.
#
# -ffp-contract=off: GCC fuses a*b+c into FMA by default, which changes the last
# bits of results between compilers and machines. viabot promises bit-identical
# output, so contraction is off everywhere, and -ffast-math is never used.
add_library(viabot_flags INTERFACE)
target_compile_options(viabot_flags INTERFACE
  -ffp-contract=off
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
target_compile_features(viabot_flags INTERFACE cxx_std_20)

option(VIABOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(VIABOT_SANITIZE)
  target_compile_options(viabot_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(viabot_flags INTERFACE -fsanitize=address,undefined)
endif()
