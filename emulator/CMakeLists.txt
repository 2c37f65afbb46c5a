# Three layers share this folder (docs/ARCHITECTURE.md):
#   sds_cpu      the ISA table, CPU, core memory, bus interface, disassembler, profiler and
#                the 920's character code (io/charset): no devices, no Cairo;
#   sds_devices  the W buffer, its channel and the devices of io/: no Cairo (the D-A
#                converter hands its pictures to an io::PictureWriter);
#   sds_machine  the Machine, its SIMH-style console and the 1965 operator: builds without
#                Cairo, so a WebAssembly build can carry it.
# Files are globbed so that a new file of the CPU joins sds_cpu without editing this one.
set(SDS_MACHINE_FILES machine.h machine.cpp console.h console.cpp operator.h operator.cpp host_stop.h
  host_stop.cpp)
file(GLOB SDS_CPU_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
list(REMOVE_ITEM SDS_CPU_FILES ${SDS_MACHINE_FILES})
list(APPEND SDS_CPU_FILES io/charset.h io/charset.cpp)
file(GLOB SDS_DEVICE_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} io/*.h io/*.cpp)
list(REMOVE_ITEM SDS_DEVICE_FILES io/charset.h io/charset.cpp)

add_library(sds_cpu ${SDS_CPU_FILES})
target_include_directories(sds_cpu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_cpu PRIVATE sds_warnings)

add_library(sds_devices ${SDS_DEVICE_FILES})
target_link_libraries(sds_devices PUBLIC sds_cpu PRIVATE sds_warnings)

add_library(sds_machine ${SDS_MACHINE_FILES})
target_link_libraries(sds_machine PUBLIC sds_devices PRIVATE sds_warnings)
# `show version` in the console.
target_compile_definitions(sds_machine PRIVATE SDS920_VERSION="${PROJECT_VERSION}")
