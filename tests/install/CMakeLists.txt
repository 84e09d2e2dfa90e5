# The installed package seen from outside: install_test.sh installs this
# build into a temporary prefix and builds tests/install/consumer and a C GLUT
# program against that prefix alone.
set(install_test_flags "")
if(GLINT_SANITIZE)
  set(install_test_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} ${CMAKE_C_COMPILER} "${install_test_flags}")
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 300)
