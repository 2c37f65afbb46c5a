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
target_link_libraries(bench_web PRIVATE sds_web)
