# The layer check on a planted tree (it fails where it must), and on the project itself.
sds_add_test(test_layer_check
  SOURCES layer_check_test.cpp
  LIBS sds_layer_check_lib)
add_test(NAME layers COMMAND sds_layer_check ${PROJECT_BINARY_DIR}/layers.txt ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
