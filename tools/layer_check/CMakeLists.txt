# The layer check (layer_check.h): CTest `layers` runs it on the manifest below.
add_library(sds_layer_check_lib layer_check.h layer_check.cpp)
target_include_directories(sds_layer_check_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_layer_check_lib PRIVATE sds_warnings)
add_executable(sds_layer_check main.cpp)
target_link_libraries(sds_layer_check PRIVATE sds_warnings sds_layer_check_lib)
