add_library(sds_emulator
  isa.cpp
  cpu.cpp
  disasm.cpp
  console.cpp
)
target_include_directories(sds_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_emulator PRIVATE sds_warnings)
