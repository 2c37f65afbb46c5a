# `cmake --install` into a temporary prefix, moved, run from another folder (install_test.cmake).
add_test(NAME install_reproduce_idp
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
