sds_add_test(test_float39
  SOURCES float39_test.cpp
  LIBS sds_fortran sds_emulator)
