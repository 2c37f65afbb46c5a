sds_add_test(test_emulator
  SOURCES isa_test.cpp cpu_test.cpp console_test.cpp simh_diff_test.cpp arith_test.cpp profile_test.cpp
  LIBS sds_machine)
# The console against /usr/bin/sds: runs the sds920 executable, so it is built first.
sds_add_test(test_simh_console SOURCES simh_console_test.cpp LIBS util)
add_dependencies(test_simh_console sds920)
