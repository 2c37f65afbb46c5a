sds_add_test(test_float39
  SOURCES float39_test.cpp
  LIBS sds_fortran sds_emulator)
if(TARGET sds_loader)
  sds_add_test(test_runtime
    SOURCES runtime_test.cpp
    LIBS sds_fortran sds_loader sds_emulator)
endif()

# The FORTRAN II compiler: phases, original's goldens, diagnostics, corpus/*.f.
sds_add_test(test_fortran_compiler
  SOURCES compiler_test.cpp
  LIBS sds_fortran sds_emulator)
if(TARGET sds_loader)
  target_link_libraries(test_fortran_compiler PRIVATE sds_loader)
  target_compile_definitions(test_fortran_compiler PRIVATE SDS_HAVE_ASSEMBLER=1)
endif()

# The run-time's I/O and statement half (io.s, fmt.s, conv.s, stmt.s) on the emulator.
if(TARGET sds_loader)
  sds_add_test(test_runtime_io
    SOURCES runtime_io_test.cpp
    LIBS sds_fortran sds_loader sds_emulator)
endif()

# `sds920 go`: compile, link with the run-time and run (fortran/go.h).
if(TARGET sds_loader)
  sds_add_test(test_fortran_go
    SOURCES go_test.cpp
    LIBS sds_fortran sds_loader sds_emulator)
endif()

# Our run-time beside the 1965 system of ../shared/sds-software (frun.bo, flib_corrected).
if(TARGET sds_loader)
  sds_add_test(test_original
    SOURCES original_test.cpp
    LIBS sds_fortran sds_loader sds_emulator)
endif()
