# The one executable. Each subcommand lives in its own cmd_*.cpp and is registered in
# main.cpp; the commands are thin: they parse options and call the libraries' API.
file(GLOB SDS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sds920 ${SDS_APP_SOURCES})
target_link_libraries(sds920 PRIVATE sds_warnings sds_emulator)
foreach(lib sds_loader sds_fortran sds_toolchain sds_model sds_listings)
  if(TARGET ${lib})
    target_link_libraries(sds920 PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(sds920 PRIVATE SDS_SHARED_DIR="${SDS_SHARED_DIR}"
  SDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
