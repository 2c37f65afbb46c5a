# sds_listings: the reproduction of the 1965 run (reproduce.h) over the memo's program,
# the Appendix E figures (figures.h) and the timing probe against the 1965 Digitek system
# (timing_probe.h).
file(GLOB SDS_LISTINGS_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h *.cpp)
add_library(sds_listings ${SDS_LISTINGS_FILES})
target_link_libraries(sds_listings PUBLIC sds_toolchain sds_model sds_pictures PRIVATE sds_warnings)
