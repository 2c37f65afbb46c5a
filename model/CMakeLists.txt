# sds_model — the native C++ model of the free-piston gasifier (memo §3, App. B/C/E/F),
# templated on the number type: double, or the 39-bit twin of the run-time (sds_float39);
# its plots are drawn on the one renderer (sds_render).
file(GLOB SDS_MODEL_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
add_library(sds_model ${SDS_MODEL_FILES})
target_include_directories(sds_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_model PUBLIC sds_float39 sds_render PRIVATE sds_warnings)
