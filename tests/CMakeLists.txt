find_package(GTest REQUIRED)
include(GoogleTest)

# sds_add_test(NAME SOURCES... LIBS libs... [LABELS slow]): one GoogleTest executable, registered with CTest.
function(sds_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE sds_warnings GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE SDS_SHARED_DIR="${SDS_SHARED_DIR}"
    SDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SDS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # A GTEST_SKIP (e.g. ../shared absent: tests/common/shared.h) is a skip in CTest too.
  set(props TIMEOUT 1200 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

foreach(dir emulator io loader fortran toolchain model listings web tools install)
  add_subdirectory(${dir})
endforeach()
