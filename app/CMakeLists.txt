# The one executable. Each subcommand lives in its own cmd_*.cpp and is registered in
# main.cpp; the commands are thin: they parse options and call the libraries' API.
file(GLOB SDS_APP_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
add_executable(sds920 ${SDS_APP_FILES})
target_link_libraries(sds920 PRIVATE sds_warnings sds_listings)
target_compile_definitions(sds920 PRIVATE SDS920_VERSION="${PROJECT_VERSION}")
