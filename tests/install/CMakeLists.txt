# install_consumer (label install): `cmake --install` of this build into a temporary prefix, a
# consumer project built against it with find_package(pantopt), and the installed executable run
# on the paper's campaign with the data it installed (tests/install/install_consumer.sh).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} ${CMAKE_COMMAND} ${Python3_EXECUTABLE}
                 ${CMAKE_CXX_COMPILER})
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600)
