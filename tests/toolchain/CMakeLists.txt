# The original Digitek compiler and loader on the emulated 920 (toolchain/digitek.h),
# checked against the golden runs of ../shared/sds-software (skipped without them).
sds_add_test(test_toolchain_digitek
  SOURCES digitek_test.cpp
  LIBS sds_toolchain)
