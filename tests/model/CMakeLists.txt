sds_add_test(test_model
  SOURCES transcript_test.cpp deck_test.cpp dynamics_test.cpp appendix_f_test.cpp csv_test.cpp limit_cycle_test.cpp
          sweep_test.cpp
  LIBS sds_model)
# `sds920 model sweep` from the command line (cli_test.sh says what each case checks).
if(TARGET sds920)
  foreach(case bad-param bad-range)
    add_test(NAME model_sweep_${case}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:sds920> ${CMAKE_CURRENT_BINARY_DIR}/cli_${case} ${case})
  endforeach()
  if(TARGET sds_listings)
    add_test(NAME model_sweep_emulated
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:sds920> ${CMAKE_CURRENT_BINARY_DIR}/cli_emulated emulated)
  endif()
endif()
