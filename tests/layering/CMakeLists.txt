# The layering check (tests/layering/check_layering.py): no layer includes a layer above it or
# another layer's internal header. Its self-test runs it on fixture/, a tree with known violations.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py
                 --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering_checker_detects_violations
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_test.py)
set_tests_properties(layering layering_checker_detects_violations
                     PROPERTIES LABELS layering TIMEOUT 60)
