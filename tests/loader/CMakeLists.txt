sds_add_test(test_loader
  SOURCES assembler_test.cpp linker_test.cpp binary_test.cpp run_test.cpp
  LIBS sds_toolchain)
