# The benchmarks, like the tests, run in the build tree and read the source tree's
# listings and run-time (SDS_SOURCE_DIR) and ../shared (SDS_SHARED_DIR).
find_package(benchmark REQUIRED)
file(GLOB SDS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${SDS_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sds_warnings benchmark::benchmark sds_listings)
  target_compile_definitions(${name} PRIVATE SDS_SHARED_DIR="${SDS_SHARED_DIR}" SDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# `sds920 bench` itself (a check of what it reports, not a timing): a script and a linked
# image, with the instruction counts they must run.
if(SDS_BUILD_TESTS AND TARGET sds920 AND TARGET sds_loader)
  set(rate "instructions in [0-9.]+ s host = [0-9.]+ M instructions/s \\(CPU [0-9.]+ s\\). emulated [0-9.]+ s on the 920 = [0-9]+ x real time")
  add_test(NAME bench_cli_script COMMAND sds920 bench --repeat 1 ${PROJECT_SOURCE_DIR}/examples/demo.sim)
  set_tests_properties(bench_cli_script PROPERTIES PASS_REGULAR_EXPRESSION "demo.sim: 3277400 ${rate}")
  set(img ${CMAKE_CURRENT_BINARY_DIR}/pop_loop)
  add_test(NAME bench_cli_image_build
    COMMAND sh -c "$<TARGET_FILE:sds920> asm ${CMAKE_CURRENT_SOURCE_DIR}/pop_loop.s -o ${img}.rel && $<TARGET_FILE:sds920> link ${img}.rel -o ${img}.img")
  set_tests_properties(bench_cli_image_build PROPERTIES FIXTURES_SETUP bench_image)
  foreach(loop fused decoded plain)
    add_test(NAME bench_cli_image_${loop} COMMAND sds920 bench --repeat 1 --loop ${loop} ${img}.img)
    set_tests_properties(bench_cli_image_${loop} PROPERTIES FIXTURES_REQUIRED bench_image
      PASS_REGULAR_EXPRESSION "pop_loop.img: 32768600 ${rate}")
  endforeach()
endif()
target_link_libraries(bench_web PRIVATE sds_web)
