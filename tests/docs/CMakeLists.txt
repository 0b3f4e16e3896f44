# Documentation checks: CONTRIBUTING.md's test tags against the CTest
# entries (tag_list.py's docstring says what it proves, including its own
# check that it can fail).
if(Python3_EXECUTABLE)
  set(docs_python ${Python3_EXECUTABLE})
else()
  set(docs_python python3)
endif()
add_test(NAME docs_tag_list
         COMMAND ${docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/tag_list.py ${CMAKE_SOURCE_DIR}/CONTRIBUTING.md
                 ${CMAKE_SOURCE_DIR}/tests)
set_tests_properties(docs_tag_list PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 60 LABELS docs)
