# sds_listings: the reproduction of the 1965 run (reproduce.h) over the memo's program,
# the operator's session (session.h), the Appendix E figures (figures.h) and the timing
# probe against the 1965 Digitek system (timing_probe.h).
add_library(sds_listings reproduce.cpp session.cpp figures.cpp timing_probe.cpp)
target_include_directories(sds_listings PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_listings PRIVATE sds_warnings PUBLIC sds_emulator sds_loader sds_fortran sds_toolchain sds_model)
