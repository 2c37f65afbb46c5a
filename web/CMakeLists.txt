# sds_web — the front panel the web page drives (front_panel.h): the machine, the
# operator and the memo's session, run in slices paced against the host's clock. Built
# natively too, so tests/web checks it without a browser and the layer check sees it.
add_library(sds_web front_panel.h front_panel.cpp)
target_link_libraries(sds_web PUBLIC sds_session PRIVATE sds_warnings)

if(NOT EMSCRIPTEN)
  return()
endif()
# The page (docs/WEB.md): a static folder, site/, with the page, sds920.js, sds920.wasm
# and sds920.data (listings/ and fortran/runtime/, preloaded into /sds920).
set(SDS_WEB_SITE ${CMAKE_CURRENT_BINARY_DIR}/site)
add_executable(sds920_web main.cpp)
target_link_libraries(sds920_web PRIVATE sds_web sds_warnings)
set_target_properties(sds920_web PROPERTIES OUTPUT_NAME sds920 SUFFIX .js RUNTIME_OUTPUT_DIRECTORY ${SDS_WEB_SITE})
# Asyncify lets sds_play/sds_command give the browser its turns in the middle of a run;
# the CPU's and the devices' functions never are on the stack at a turn, so they are
# left uninstrumented (their speed is the native code's).
target_link_options(sds920_web PRIVATE
  -sASYNCIFY -sASYNCIFY_STACK_SIZE=65536 "-sASYNCIFY_REMOVE=[\"sds::Cpu::*\",\"sds::io::*\"]"
  -sALLOW_MEMORY_GROWTH=1 -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString,FS
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/listings@/sds920/listings"
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/fortran/runtime@/sds920/fortran/runtime"
  "SHELL:--exclude-file *.cpp" "SHELL:--exclude-file *.h" "SHELL:--exclude-file CMakeLists.txt")
# The preloaded files are inputs of the link: a changed deck or procedure packs anew.
file(GLOB_RECURSE SDS_WEB_DATA CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/listings/*.f ${PROJECT_SOURCE_DIR}/listings/*.s
  ${PROJECT_SOURCE_DIR}/listings/*.dat ${PROJECT_SOURCE_DIR}/listings/*.op ${PROJECT_SOURCE_DIR}/listings/*.txt ${PROJECT_SOURCE_DIR}/listings/*.ptp
  ${PROJECT_SOURCE_DIR}/fortran/runtime/*)
list(JOIN SDS_WEB_DATA ";" SDS_WEB_DATA_LIST)
set_property(TARGET sds920_web PROPERTY LINK_DEPENDS "${SDS_WEB_DATA_LIST}")
foreach(f index.html panel.js panel.css)
  configure_file(page/${f} ${SDS_WEB_SITE}/${f} COPYONLY)
endforeach()
