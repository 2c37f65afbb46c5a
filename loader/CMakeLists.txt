add_library(sds_loader
  charset.cpp
  object.cpp
  assembler.cpp
  sds_binary.cpp
  digitek_deck.cpp
  linker.cpp
  image.cpp
  console_load.cpp
)
target_include_directories(sds_loader PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_loader PUBLIC sds_emulator PRIVATE sds_warnings)
