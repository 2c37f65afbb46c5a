# sds_listings: the reproduction of the 1965 run (reproduce.h) over the memo's program,
# the Appendix E figures (figures.h) and the timing probe against the 1965 Digitek system
# (timing_probe.h).
# sds_session (session.h): the memo's program built and loaded, procedures played; no
# Cairo, so the web page (web/) carries it.
add_library(sds_session session.h session.cpp)
target_link_libraries(sds_session PUBLIC sds_toolchain PRIVATE sds_warnings)
if(EMSCRIPTEN)
  return()
endif()
file(GLOB SDS_LISTINGS_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
list(REMOVE_ITEM SDS_LISTINGS_FILES session.h session.cpp)
add_library(sds_listings ${SDS_LISTINGS_FILES})
target_link_libraries(sds_listings PUBLIC sds_session sds_model sds_pictures PRIVATE sds_warnings)
