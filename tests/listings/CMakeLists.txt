sds_add_test(test_listings
  SOURCES listings_test.cpp card_source.cpp
  LIBS sds_emulator)
