add_library(sds_emulator
  isa.cpp
  cpu.cpp
  disasm.cpp
  console.cpp
  machine.cpp
  operator.cpp
  io/charset.cpp
  io/io_system.cpp
  io/devices.cpp
  io/dac.cpp
)
target_include_directories(sds_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_emulator PRIVATE sds_warnings)
# The D-A converter's plotter and oscilloscope pictures (PNG, SVG, PDF).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(sds_emulator PUBLIC PkgConfig::CAIRO)
