sds_add_test(test_listings
  SOURCES listings_test.cpp card_source.cpp
  LIBS sds_machine)
# The same listings through the project's compiler.
sds_add_test(test_listings_compile
  SOURCES compile_test.cpp
  LIBS sds_fortran)
# DMATH1/FMATH1 and DACON run on the emulated 920 with the project's run-time (fortran/runtime).
sds_add_test(test_listings_dmath1
  SOURCES dmath1_test.cpp dacon_test.cpp
  LIBS sds_float39 sds_toolchain)
# listings/procedures/*.op through the operator tool, as `sds920 go --operator`, and
# idp-start.op against `sds920 reproduce idp`.
sds_add_test(test_listings_procedures
  SOURCES procedure_test.cpp
  LIBS sds_listings)
# The same through the command line: `sds920 operate --memo listings/procedures/idp-start.op`
# types byte for byte what `sds920 reproduce idp` types.
add_test(NAME operate_idp_start_as_reproduce_idp
  COMMAND ${CMAKE_COMMAND} -DSDS920=$<TARGET_FILE:sds920> -DSOURCE=${PROJECT_SOURCE_DIR}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/operate-idp -P ${CMAKE_CURRENT_SOURCE_DIR}/operate_idp_test.cmake)
# The whole program through listings/reproduce.h: App. E transcript, 40 ODP cycles
# against the native model (about 8 s; slow under the sanitizers).
sds_add_test(test_listings_transcript
  SOURCES transcript_test.cpp
  LIBS sds_listings
  LABELS slow)
# The native model in the 39-bit arithmetic against the emulated typewriter, line for
# line: the IDP start and 40 cycles of the ODP start (issue 14 item 3; about 7 s).
sds_add_test(test_listings_twin
  SOURCES twin_test.cpp
  LIBS sds_listings
  LABELS slow)
# Where the 920's time goes (reproduce --profile), on the IDP start (about 1 s).
sds_add_test(test_listings_profile
  SOURCES profile_test.cpp
  LIBS sds_listings)
# The memo's Appendix E figures from the emulated plotter and oscilloscope (figures.h):
# single figures with few cycles (a few seconds), and every figure with the defaults.
sds_add_test(test_listings_figures
  SOURCES figures_test.cpp
  LIBS sds_listings)
# Our run-time's times against the 1965 Digitek system's on the same 920 (under a second).
sds_add_test(test_listings_timing_probe
  SOURCES timing_probe_test.cpp
  LIBS sds_listings)
sds_add_test(test_listings_figures_slow
  SOURCES figures_slow_test.cpp
  LIBS sds_listings
  LABELS slow)
