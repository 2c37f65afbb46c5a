# sds_fortran: the FORTRAN II compiler (one file per phase: cards, lexer, parser, sema,
# codegen, compiler driver), the run-time interface runtime_abi.h shared with
# fortran/runtime/*.s, and the floating-point twin (float39). Sources are globbed so the
# run-time author's files join the library without editing this file.
file(GLOB SDS_FORTRAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sds_fortran ${SDS_FORTRAN_SOURCES})
target_include_directories(sds_fortran PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_fortran PRIVATE sds_warnings PUBLIC sds_emulator)
if(TARGET sds_loader)
  target_link_libraries(sds_fortran PUBLIC sds_loader)
endif()
