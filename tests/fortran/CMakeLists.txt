sds_add_test(test_float39
  SOURCES float39_test.cpp
  LIBS sds_float39 sds_cpu)
sds_add_test(test_runtime
  SOURCES runtime_test.cpp
  LIBS sds_float39 sds_fortran sds_loader sds_machine)

# The FORTRAN II compiler: phases, original's goldens, diagnostics, corpus/*.f.
sds_add_test(test_fortran_compiler
  SOURCES compiler_test.cpp
  LIBS sds_fortran sds_loader sds_machine)

# The run-time's I/O and statement half (io.s, fmt.s, conv.s, stmt.s) on the emulator.
sds_add_test(test_runtime_io
  SOURCES runtime_io_test.cpp
  LIBS sds_float39 sds_toolchain)

# `sds920 go`: compile, link with the run-time and run (toolchain/go.h).
sds_add_test(test_fortran_go
  SOURCES go_test.cpp
  LIBS sds_toolchain)

# Our run-time beside the 1965 system of ../shared/sds-software (frun.bo, flib_corrected).
sds_add_test(test_original
  SOURCES original_test.cpp
  LIBS sds_float39 sds_fortran sds_loader sds_machine)
