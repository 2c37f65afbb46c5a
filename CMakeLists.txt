cmake_minimum_required(VERSION 3.25)
project(sds920 VERSION 0.1 LANGUAGES CXX)

# One executable (sds920) with subcommands; one library per top-level folder.
# Dependencies point one way: emulator <- loader <- fortran <- toolchain <- model/listings <- app.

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

# Where the shared material (SIMH scripts, SDS decks, references) sits: ../shared beside
# the checkout. Tests that need it skip with a clear message when it is absent.
get_filename_component(SDS_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
set(SDS_SHARED_DIR "${SDS_SHARED_DIR}" CACHE PATH "The project's ../shared folder")

# Which folders to build (all by default); a developer working on one part while others
# are mid-change can build a subset, e.g. -DSDS_SUBDIRS="emulator;app".
set(SDS_SUBDIRS "emulator;loader;fortran;toolchain;model;listings;app" CACHE STRING "folders to build")
foreach(dir ${SDS_SUBDIRS})
  if(EXISTS "${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

if(SDS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SDS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
