# sds_model — the native C++ model of the free-piston gasifier (memo §3, App. B/C/E/F),
# templated on the number type: double, or the 39-bit twin of the run-time (sds_float39);
# its plots are drawn on the one renderer (sds_render). Eigen: the adaptive integrator's
# tableau (adaptive.cpp), the limit cycle's state vectors, Newton solves and Floquet
# multipliers (limit_cycle.h).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
file(GLOB SDS_MODEL_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
add_library(sds_model ${SDS_MODEL_FILES})
target_include_directories(sds_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_model PUBLIC sds_float39 sds_render Eigen3::Eigen PRIVATE sds_warnings)
