sds_add_test(test_listings
  SOURCES listings_test.cpp card_source.cpp
  LIBS sds_emulator)
# The same listings through the project's compiler, once it is in the build.
if(TARGET sds_fortran)
  sds_add_test(test_listings_compile
    SOURCES compile_test.cpp
    LIBS sds_fortran)
endif()
