sds_add_test(test_model
  SOURCES transcript_test.cpp deck_test.cpp dynamics_test.cpp appendix_f_test.cpp csv_test.cpp limit_cycle_test.cpp
          sweep_test.cpp
  LIBS sds_model)
# `sds920 model sweep` with a bad --param: the message, and exit status 1.
if(TARGET sds920)
  add_test(NAME model_sweep_bad_param
    COMMAND sh -c "out=$(\"$0\" model sweep --param FOO=1:2:3 --csv /dev/null 2>&1); st=$?; echo \"$out\"; \
test $st -eq 1 && echo \"$out\" | grep -q 'unknown parameter FOO'" $<TARGET_FILE:sds920>)
  add_test(NAME model_sweep_bad_range
    COMMAND sh -c "out=$(\"$0\" model sweep --param W=-1:2:3 --csv /dev/null 2>&1); st=$?; echo \"$out\"; \
test $st -eq 1 && echo \"$out\" | grep -q 'W must be greater than 0'" $<TARGET_FILE:sds920>)
endif()
