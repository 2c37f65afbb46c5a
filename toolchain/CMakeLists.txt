# sds_toolchain — what drives the machine for the toolchain: build_program (compile,
# assemble, link, load into a Machine), `go`, the console's `load` command. Files are
# globbed: a new driver (toolchain/NAME.{h,cpp}) joins without editing this file.
file(GLOB SDS_TOOLCHAIN_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
add_library(sds_toolchain ${SDS_TOOLCHAIN_FILES})
target_link_libraries(sds_toolchain PUBLIC sds_fortran sds_loader sds_machine PRIVATE sds_warnings)

# `go` without --operator plays listings/procedures/go.op, built in as text so that `go`
# needs no data files beyond the run-time.
set(SDS_GO_OP_FILE ${PROJECT_SOURCE_DIR}/listings/procedures/go.op)
file(READ ${SDS_GO_OP_FILE} SDS_GO_OP)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/toolchain/go_procedure.inc
  CONTENT "// Generated from listings/procedures/go.op by toolchain/CMakeLists.txt.\nR\"op(@SDS_GO_OP@)op\"\n" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SDS_GO_OP_FILE})
target_include_directories(sds_toolchain PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
