sds_add_test(test_model
  SOURCES transcript_test.cpp deck_test.cpp dynamics_test.cpp appendix_f_test.cpp csv_test.cpp
  LIBS sds_model)
