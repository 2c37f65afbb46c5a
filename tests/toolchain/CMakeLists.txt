# The original Digitek compiler and loader on the emulated 920 (toolchain/digitek.h),
# checked against the golden runs of ../shared/sds-software (skipped without them).
sds_add_test(test_toolchain_digitek
  SOURCES digitek_test.cpp
  LIBS sds_toolchain)

# The command line: `sds920 fortran --digitek`, `--deck` and `--compare` (needs the decks).
set(SDS_DIGITEK_PACK "${SDS_SHARED_DIR}/sds-software")
if(TARGET sds920 AND EXISTS "${SDS_DIGITEK_PACK}/decks/fortran/fort")
  set(out "${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME cli_fortran_digitek_punches_the_golden_hello_deck
    COMMAND sds920 fortran --digitek "${SDS_DIGITEK_PACK}/decks/fortran/hello.f" --deck "${out}/hello-digitek.bo"
            --listing "${out}/hello-digitek.lst")
  set_tests_properties(cli_fortran_digitek_punches_the_golden_hello_deck PROPERTIES FIXTURES_SETUP digitek_hello)
  add_test(NAME cli_fortran_our_deck_is_the_golden_hello_deck
    COMMAND sds920 fortran "${SDS_DIGITEK_PACK}/decks/fortran/hello.f" -o "${out}/hello-ours.s" --deck "${out}/hello-ours.bo")
  set_tests_properties(cli_fortran_our_deck_is_the_golden_hello_deck PROPERTIES FIXTURES_SETUP our_hello)
  foreach(who digitek ours)
    add_test(NAME cli_fortran_${who}_hello_deck_equals_golden_S2
      COMMAND ${CMAKE_COMMAND} -E compare_files "${out}/hello-${who}.bo" "${SDS_DIGITEK_PACK}/golden/S2-compile-hello/hello.bo")
  endforeach()
  set_tests_properties(cli_fortran_digitek_hello_deck_equals_golden_S2 PROPERTIES FIXTURES_REQUIRED digitek_hello)
  set_tests_properties(cli_fortran_ours_hello_deck_equals_golden_S2 PROPERTIES FIXTURES_REQUIRED our_hello)
  add_test(NAME cli_fortran_compare_the_memo_main_program
    COMMAND sds920 fortran --compare "${PROJECT_SOURCE_DIR}/listings/main.f")
  set_tests_properties(cli_fortran_compare_the_memo_main_program PROPERTIES
    PASS_REGULAR_EXPRESSION "^[$]+: identical" FAIL_REGULAR_EXPRESSION "differs|not compared")
  add_test(NAME cli_fortran_digitek_missing_decks_say_where
    COMMAND sds920 fortran --digitek "${SDS_DIGITEK_PACK}/decks/fortran/hello.f" --decks /nonexistent)
  set_tests_properties(cli_fortran_digitek_missing_decks_say_where PROPERTIES
    PASS_REGULAR_EXPRESSION "deck 'fort' is not in /nonexistent")
else()
  message(STATUS "the Digitek decks are not in ${SDS_DIGITEK_PACK}: the sds920 fortran --digitek tests are left out")
endif()
