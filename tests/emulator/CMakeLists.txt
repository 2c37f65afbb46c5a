sds_add_test(test_emulator
  SOURCES isa_test.cpp cpu_test.cpp console_test.cpp simh_diff_test.cpp arith_test.cpp profile_test.cpp
    loop_variants_test.cpp
  LIBS sds_machine)
