sds_add_test(test_io
  SOURCES charset_test.cpp channel_test.cpp devices_test.cpp plotter_test.cpp machine_test.cpp operator_test.cpp
  LIBS sds_machine sds_pictures)

# The SDS software pack's golden runs (real Digitek FORTRAN II decks, SIMH captures):
# several seconds each, so one CTest entry labelled `slow`.
add_executable(test_io_golden golden_test.cpp)
target_link_libraries(test_io_golden PRIVATE sds_warnings GTest::gtest_main sds_machine)
target_compile_definitions(test_io_golden PRIVATE SDS_SHARED_DIR="${SDS_SHARED_DIR}"
  SDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SDS_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME io_golden COMMAND test_io_golden)
set_tests_properties(io_golden PROPERTIES LABELS slow TIMEOUT 1200 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The machine layer without the render layer: builds and links without Cairo.
sds_add_test(test_machine_without_pictures
  SOURCES no_pictures_test.cpp
  LIBS sds_machine)
