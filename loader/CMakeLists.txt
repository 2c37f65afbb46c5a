# sds_loader — the SYMBOL-style assembler, object format, SDS standard binary records,
# linking loader and the memo's memory map. It knows the machine through the ISA table
# (and the 920's character code) only: sds_cpu.
file(GLOB SDS_LOADER_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
add_library(sds_loader ${SDS_LOADER_FILES})
target_link_libraries(sds_loader PUBLIC sds_cpu PRIVATE sds_warnings)
