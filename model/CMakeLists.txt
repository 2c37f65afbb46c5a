# sds_model — the native C++ model of the free-piston gasifier (memo §3, App. B/C/E/F).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# Eigen: the adaptive integrator's tableau (adaptive.cpp), the limit cycle's state vectors,
# Newton solves and Floquet multipliers (limit_cycle.h).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(sds_model
  deck.cpp
  adaptive.cpp
  analysis.cpp
  appendix_f.cpp
  plots.cpp
  limit_cycle.cpp
  sweep.cpp
  sweep_plots.cpp
)
target_include_directories(sds_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_model PRIVATE sds_warnings PUBLIC PkgConfig::CAIRO)
target_link_libraries(sds_model PUBLIC Eigen3::Eigen)
# The 39-bit floating-point twin (fortran/float39.h) lives in the fortran library.
if(TARGET sds_fortran AND EXISTS "${PROJECT_SOURCE_DIR}/fortran/float39.h")
  target_link_libraries(sds_model PUBLIC sds_fortran)
  target_compile_definitions(sds_model PUBLIC SDS_MODEL_HAVE_FLOAT39=1)
endif()
target_compile_definitions(sds_model PUBLIC SDS_MODEL_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
