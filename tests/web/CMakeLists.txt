# The web page's front panel (web/front_panel.h) natively: the procedures, the switches,
# the keyboard, HALT and the pacing, without a browser.
sds_add_test(test_web
  SOURCES front_panel_test.cpp
  LIBS sds_web sds_listings)
