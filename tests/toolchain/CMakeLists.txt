# The original Digitek compiler and loader on the emulated 920 (toolchain/digitek.h),
# checked against the golden runs of ../shared/sds-software (skipped without them).
sds_add_test(test_toolchain_digitek
  SOURCES digitek_test.cpp
  LIBS sds_toolchain)

# The memo program through the original loader and through ours: the same map and words.
sds_add_test(test_toolchain_memo_map
  SOURCES memo_map_test.cpp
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
  # `sds920 link --digitek`: the original loader maps our hello deck as golden S3 maps the original's
  add_test(NAME cli_link_digitek_maps_our_hello_deck_as_golden_S3
    COMMAND sds920 link --digitek "${out}/hello-ours.bo" -o "${out}/hello-digitek.img" --map -)
  set_tests_properties(cli_link_digitek_maps_our_hello_deck_as_golden_S3 PROPERTIES FIXTURES_REQUIRED our_hello
    PASS_REGULAR_EXPRESSION "[*]PROGRAM  03216  03206  03452     165")
  # `sds920 asm --deck`: SDS standard binary, which our linker reads back
  add_test(NAME cli_asm_deck_punches_standard_binary
    COMMAND sds920 asm "${PROJECT_SOURCE_DIR}/listings/dacon.s" -o "${out}/dacon.rel" --deck "${out}/dacon.bo")
  set_tests_properties(cli_asm_deck_punches_standard_binary PROPERTIES FIXTURES_SETUP dacon_deck)
  add_test(NAME cli_asm_deck_reads_back
    COMMAND sds920 disasm "${out}/dacon.bo")
  set_tests_properties(cli_asm_deck_reads_back PROPERTIES FIXTURES_REQUIRED dacon_deck
    PASS_REGULAR_EXPRESSION "checksums good.*UNIT DACON .* size 107")
  add_test(NAME cli_fortran_digitek_missing_decks_say_where
    COMMAND sds920 fortran --digitek "${SDS_DIGITEK_PACK}/decks/fortran/hello.f" --decks /nonexistent)
  set_tests_properties(cli_fortran_digitek_missing_decks_say_where PROPERTIES
    PASS_REGULAR_EXPRESSION "deck 'fort' is not in /nonexistent")
else()
  message(STATUS "the Digitek decks are not in ${SDS_DIGITEK_PACK}: the sds920 fortran --digitek tests are left out")
endif()
