# The tree's floors and its include scheme (tests/layering/check_layering.sh).
add_test(NAME layering.includes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})
