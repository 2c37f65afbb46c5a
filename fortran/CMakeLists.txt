# sds_float39 — the bit-exact C++ twin of the run-time's floating point (float39.h): the
# native model instantiates its physics with it, so it is a library of its own and the
# model does not link the compiler.
add_library(sds_float39 float39.h float39.cpp float39_constants.inc)
target_include_directories(sds_float39 PUBLIC ${PROJECT_SOURCE_DIR})
# It reaches the 920's MUL and DIV (emulator/arith.h, header-only) through sds_cpu.
target_link_libraries(sds_float39 PUBLIC sds_cpu PRIVATE sds_warnings)

# sds_fortran — the FORTRAN II compiler (one file per phase: cards, lexer, parser, sema,
# codegen, compiler driver) and runtime_abi.h, the interface shared with
# fortran/runtime/*.s. Files are globbed so that a new phase or helper joins without
# editing this file; it knows the machine through the ISA table (sds_cpu) only, and the
# object formats it punches (the Digitek deck, the 920's card code) through sds_loader,
# and converts REAL constants as the original compiler does through sds_float39
# (compiler_real, shared with the native model's constants).
file(GLOB SDS_FORTRAN_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
list(REMOVE_ITEM SDS_FORTRAN_FILES float39.h float39.cpp)
add_library(sds_fortran ${SDS_FORTRAN_FILES})
target_link_libraries(sds_fortran PUBLIC sds_loader sds_float39 PRIVATE sds_warnings)
