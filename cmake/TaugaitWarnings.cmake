# Our own code is compiled with every warning as an error. Generated code (fastddsgen output) is
# not ours and is consumed through SYSTEM include directories instead.
add_library(taugait_warnings INTERFACE)
target_compile_options(taugait_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
# No -ffast-math, no -march=native: bit-reproducible physics and control need IEEE semantics and
# one instruction selection (see ../shared/reference/bullet.md, determinism).
