cmake_minimum_required(VERSION 3.25)
project(sds920 VERSION 0.1 LANGUAGES CXX)

# One executable (sds920) with subcommands. The CMake targets are the layers
# (docs/ARCHITECTURE.md); each depends only on the ones below it:
#   sds_cpu <- sds_devices <- sds_machine;  sds_cpu <- sds_loader, sds_float39 <- sds_fortran;
#   sds_render (Cairo) <- sds_pictures (with sds_devices);
#   sds_fortran + sds_loader + sds_machine <- sds_toolchain <- sds_session <- sds_web (the page);
#   sds_float39 + sds_render <- sds_model;  sds_session + sds_model + sds_pictures <- sds_listings <- sds920.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SDS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SDS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SDS_BUILD_BENCH "Build the Google Benchmark targets" ON)
# libFuzzer targets (fuzz/): clang only, in a build directory of their own (tools/fuzz.sh).
option(SDS_FUZZ "Build the libFuzzer targets (clang, ASan+UBSan)" OFF)
if(SDS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SDS_FUZZ needs clang: configure with CC=clang CXX=clang++")
endif()

add_library(sds_warnings INTERFACE)
target_compile_options(sds_warnings INTERFACE -Wall -Wextra -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # g++ 12 at -O3 reports "literal" + std::string as an overlapping memcpy (GCC bug 105329).
  target_compile_options(sds_warnings INTERFACE -Wno-restrict)
endif()
if(SDS_SANITIZE)
  target_compile_options(sds_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(sds_warnings INTERFACE -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # g++ 12 with the sanitizers reports std::regex's std::function members as "maybe
    # uninitialized" (a known false positive of -O1 + ASan instrumentation).
    target_compile_options(sds_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(SDS_FUZZ)
  # Every library is instrumented for coverage and checked by ASan and UBSan; a fault
  # aborts (-fno-sanitize-recover) so that libFuzzer records the input.
  target_compile_options(sds_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(sds_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Where the shared material (SIMH scripts, SDS decks, references) sits for the tests:
# ../shared beside the checkout. Tests that need it skip with a clear message when it is
# absent.
get_filename_component(SDS_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
set(SDS_SHARED_DIR "${SDS_SHARED_DIR}" CACHE PATH "The project's ../shared folder")

if(EMSCRIPTEN)
  # The web page (docs/WEB.md; the `web` preset of CMakePresets.json): the layers without
  # Cairo, the memo's session and web/, nothing else. Emscripten's exceptions make every
  # call that might unwind through a function with a landing pad a call through
  # JavaScript, so only the files that catch (what bad input throws: the console, the
  # operator's parser, the card reader, the FORTRAN parser ...) are compiled to catch;
  # elsewhere a throw unwinds to the nearest of them. The files are found by their
  # `catch (`, so a new one cannot be missed.
  set(SDS_WEB_DIRS emulator loader fortran toolchain listings web)
  set(SDS_WEB_CATCHING "")
  foreach(dir ${SDS_WEB_DIRS})
    file(GLOB_RECURSE files CONFIGURE_DEPENDS ${dir}/*.cpp)
    foreach(f ${files})
      file(STRINGS ${f} catches REGEX "catch \\(")
      if(catches)
        list(APPEND SDS_WEB_CATCHING ${f})
      endif()
    endforeach()
  endforeach()
  add_link_options(-fexceptions)
  foreach(dir ${SDS_WEB_DIRS})
    add_subdirectory(${dir})
  endforeach()
  set_source_files_properties(${SDS_WEB_CATCHING} TARGET_DIRECTORY sds_cpu sds_loader sds_fortran sds_toolchain
    sds_session sds_web PROPERTIES COMPILE_OPTIONS -fexceptions)
  message(STATUS "web: compiled to catch exceptions: ${SDS_WEB_CATCHING}")
  return()
endif()

foreach(dir emulator render loader fortran toolchain model listings web app)
  add_subdirectory(${dir})
endforeach()

# What sds920 reads at run time (app/data_paths.h): installed under share/sds920, laid
# out as the source tree; the executable finds it as ../share/sds920 beside itself.
install(TARGETS sds920 RUNTIME DESTINATION bin)
install(DIRECTORY fortran/runtime DESTINATION share/sds920/fortran FILES_MATCHING PATTERN "*.s" PATTERN "*.md")
install(DIRECTORY listings/ DESTINATION share/sds920/listings FILES_MATCHING
  PATTERN "*.f" PATTERN "*.s" PATTERN "*.md" PATTERN "*.dat" PATTERN "*.ptp" PATTERN "*.op" PATTERN "*.txt"
  PATTERN "CMakeLists.txt" EXCLUDE)
install(DIRECTORY model/data DESTINATION share/sds920/model)
install(FILES examples/demo.sim DESTINATION share/sds920/examples)
install(FILES README.md DESTINATION share/doc/sds920)
install(DIRECTORY docs/ DESTINATION share/doc/sds920/docs)
# The build tree's share/sds920 is the same layout, its folders links to the source
# tree's: build/app/sds920 finds them as an installed one does (and ../shared beside
# the source tree).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/sds920)
foreach(dir fortran listings model examples)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/sds920/${dir} SYMBOLIC)
endforeach()

# The layers as CMake knows them (each target's folder, files and links), for the layer
# check (tools/layer_check): a file may include only headers of its own target and of the
# targets it links. The machine layer and below must build without Cairo.
set(SDS_LAYERS sds_cpu sds_devices sds_machine sds_render sds_pictures sds_loader sds_float39 sds_fortran
  sds_toolchain sds_session sds_web sds_model sds_listings sds920)
set(SDS_NO_CAIRO sds_cpu sds_devices sds_machine sds_loader sds_float39 sds_fortran sds_toolchain sds_session
  sds_web)
set(manifest "")
foreach(t ${SDS_LAYERS})
  string(APPEND manifest "target ${t}\ndir $<TARGET_PROPERTY:${t},SOURCE_DIR>\n"
    "sources $<TARGET_PROPERTY:${t},SOURCES>\nlinks $<TARGET_PROPERTY:${t},LINK_LIBRARIES>\n")
  if(t IN_LIST SDS_NO_CAIRO)
    string(APPEND manifest "forbid PkgConfig::CAIRO\n")
  endif()
endforeach()
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/layers.txt CONTENT "${manifest}")

if(SDS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tools/layer_check)
  add_subdirectory(tests)
endif()
if(SDS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SDS_FUZZ)
  add_subdirectory(fuzz)
endif()
