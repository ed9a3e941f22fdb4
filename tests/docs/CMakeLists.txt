# The documentation's code is the code that is built: README snippets equal samples/snippets/.
add_test(NAME readme_snippets_match_their_files
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippets.cmake)
set_tests_properties(readme_snippets_match_their_files PROPERTIES LABELS docs)

# The house style is clang-format's (.clang-format, clang-format 14 as Debian 12 ships it): every C++
# file as it formats it, so that a format run changes nothing.
find_program(PCL_TERRAIN_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(PCL_TERRAIN_CLANG_FORMAT)
  file(GLOB_RECURSE _cxx_sources CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/pcl_terrain/*.cpp ${PROJECT_SOURCE_DIR}/pcl_terrain/*.h
       ${PROJECT_SOURCE_DIR}/pcl_terrain/*.hpp ${PROJECT_SOURCE_DIR}/apps/*.cpp
       ${PROJECT_SOURCE_DIR}/apps/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h
       ${PROJECT_SOURCE_DIR}/samples/*.cpp)
  add_test(NAME source_is_clang_formatted
    COMMAND ${PCL_TERRAIN_CLANG_FORMAT} --dry-run -Werror ${_cxx_sources})
  set_tests_properties(source_is_clang_formatted PROPERTIES LABELS docs)
else()
  message(STATUS "pcl_terrain: no clang-format: the source format is not checked")
endif()
# What clang-format itself does to a long trailing ///< comment: split the declaration or the
# comment. Such comments go above their declarations (tests/docs/check_comment_layout.py).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME doc_comments_are_not_split
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_comment_layout.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(doc_comments_are_not_split PROPERTIES LABELS docs)
endif()
# The module picture of docs/ARCHITECTURE.md holds: no module includes a module above it, nothing
# in the library or the bindings includes the tools' layer (apps/).
if(Python3_Interpreter_FOUND)
  add_test(NAME modules_keep_their_layering
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_module_layering.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(modules_keep_their_layering PROPERTIES LABELS docs)
endif()
