# The documentation's code is the code that is built: README snippets equal samples/snippets/.
add_test(NAME readme_snippets_match_their_files
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippets.cmake)
set_tests_properties(readme_snippets_match_their_files PROPERTIES LABELS docs)
