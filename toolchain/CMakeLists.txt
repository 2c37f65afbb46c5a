# sds_toolchain — what drives the machine for the toolchain: build_program (compile,
# assemble, link, load into a Machine), `go`, the console's `load` command. Files are
# globbed: a new driver (toolchain/NAME.{h,cpp}) joins without editing this file.
file(GLOB SDS_TOOLCHAIN_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
add_library(sds_toolchain ${SDS_TOOLCHAIN_FILES})
target_link_libraries(sds_toolchain PUBLIC sds_fortran sds_loader sds_machine PRIVATE sds_warnings)

# The toolchain's operators, built in as text so that `go` and the Digitek runs need no
# data files beyond the run-time and the decks: go.op (`go` without --operator),
# digitek-compile.op and digitek-load.op (toolchain/digitek.h).
foreach(proc go digitek-compile digitek-load)
  set(SDS_OP_FILE ${PROJECT_SOURCE_DIR}/listings/procedures/${proc}.op)
  file(READ ${SDS_OP_FILE} SDS_OP_TEXT)
  string(REPLACE "-" "_" SDS_OP_INC ${proc})
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/toolchain/${SDS_OP_INC}_procedure.inc
    CONTENT "// Generated from listings/procedures/${proc}.op by toolchain/CMakeLists.txt.\nR\"op(@SDS_OP_TEXT@)op\"\n" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SDS_OP_FILE})
endforeach()
target_include_directories(sds_toolchain PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
