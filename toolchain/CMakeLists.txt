# sds_toolchain: drives the toolchains on the emulated machine — the original Digitek
# FORTRAN II compiler and loader decks (digitek.h).
file(GLOB SDS_TOOLCHAIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sds_toolchain ${SDS_TOOLCHAIN_SOURCES})
target_include_directories(sds_toolchain PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_toolchain PRIVATE sds_warnings PUBLIC sds_emulator sds_loader sds_fortran)
