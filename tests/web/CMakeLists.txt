# The web page's front panel (web/front_panel.h) natively: the procedures, the switches,
# the keyboard, HALT and the pacing, without a browser.
sds_add_test(test_web
  SOURCES front_panel_test.cpp
  LIBS sds_web sds_listings)

# The page itself (docs/WEB.md): web_site builds it with Emscripten (tools/web.sh, its own
# build folder, as the README's command does), web_browser drives it in headless
# Chromium against this build's sds920. Each is skipped (status 77) with the reason when
# emscripten or chromium is not installed.
set(SDS_WEB_BUILD ${PROJECT_BINARY_DIR}/web-site)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME web_site COMMAND ${PROJECT_SOURCE_DIR}/tools/web.sh build ${SDS_WEB_BUILD})
set_tests_properties(web_site PROPERTIES FIXTURES_SETUP web_site SKIP_RETURN_CODE 77 TIMEOUT 1800 LABELS web)
set(SDS_WEB_BENCH "")
if(SDS_BUILD_BENCH)
  set(SDS_WEB_BENCH --bench $<TARGET_FILE:bench_web>)  # the native figures beside the page's
endif()
add_test(NAME web_browser
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py --site ${SDS_WEB_BUILD}/web/site
    --sds920 $<TARGET_FILE:sds920> --screenshot ${CMAKE_CURRENT_BINARY_DIR}/odp-panel.png ${SDS_WEB_BENCH})
set_tests_properties(web_browser PROPERTIES FIXTURES_REQUIRED web_site SKIP_RETURN_CODE 77 TIMEOUT 1800
  LABELS web RUN_SERIAL TRUE)
