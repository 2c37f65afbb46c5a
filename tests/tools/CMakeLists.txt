# The layer check on a planted tree (it fails where it must), and on the project itself.
sds_add_test(test_layer_check
  SOURCES layer_check_test.cpp
  LIBS sds_layer_check_lib)
add_test(NAME layers COMMAND sds_layer_check ${PROJECT_BINARY_DIR}/layers.txt ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# The sds920 executable as a user runs it: limits, nothing lost (SIGTERM, /dev/full, a
# directory as output path), go's streams and options.
sds_add_test(test_runs_cli SOURCES runs_cli_test.cpp)
add_dependencies(test_runs_cli sds920)

# A linked program travels: self-loading tape and deck booted here and on SIMH 3.8-1.
sds_add_test(test_travel_cli SOURCES travel_cli_test.cpp)
add_dependencies(test_travel_cli sds920)

# Tested documentation: every command block of README.md and docs/*.md runs in a copy of
# the repository (tools/doc_test.py), and the checker itself fails where it must.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/doc_test.py
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} $<TARGET_FILE:sds920>)
  set_tests_properties(docs PROPERTIES TIMEOUT 1800)
  add_test(NAME doc_test_check COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/doc_test_check.py
    ${PROJECT_SOURCE_DIR} $<TARGET_FILE:sds920>)
else()
  message(WARNING "python3 not found: the documentation test (tools/doc_test.py) is not added")
endif()

# --fast in the interactive operator: paced to the wall clock without it, not with it.
if(Python3_Interpreter_FOUND)
  add_test(NAME interactive_fast COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/interactive_fast_test.py
    $<TARGET_FILE:sds920> ${CMAKE_CURRENT_BINARY_DIR}/interactive_fast)
  set_tests_properties(interactive_fast PROPERTIES TIMEOUT 300)
endif()

# The suite without ../shared, as on a user's clone (labelled slow: once, in the Release pass).
if(Python3_Interpreter_FOUND)
  add_test(NAME user_clone COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/user_clone.py ${PROJECT_BINARY_DIR})
  set_tests_properties(user_clone PROPERTIES LABELS slow TIMEOUT 1800)
endif()
