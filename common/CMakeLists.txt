# Plain C++ helpers every library may use: invariants, the joint types, the
# timed joint trajectory, atomic file writes, child processes, data files,
# the build's identity, the table of validated quantities, percentiles, UTF-8 checks, the CSV and
# Markdown table writers, the stopwatch.
add_library(spatula_common STATIC
  atomic_file.cc
  resources.cc
  subprocess.cc
  quantities.cc
  stats.cc
  proportion.cc
  utf8.cc
  csv.cc
  markdown_table.cc
  build_info.cc
  xml_text.cc
  exact_tests.cc
)
spatula_library(spatula_common common EXPORT_NAME common)
target_link_libraries(spatula_common PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
# The source tree, as the last place to look for data files; only
# resources.cc is compiled with it.
set_source_files_properties(resources.cc PROPERTIES
  COMPILE_DEFINITIONS "SPATULA_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# The source's git describe when configured (common/build_info.h); only
# build_info.cc is compiled with it.
execute_process(COMMAND git describe --always --dirty
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SPATULA_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_describe_status)
if(NOT git_describe_status EQUAL 0 OR SPATULA_GIT_DESCRIBE STREQUAL "")
  set(SPATULA_GIT_DESCRIBE unknown)
endif()
set_source_files_properties(build_info.cc PROPERTIES
  COMPILE_DEFINITIONS "SPATULA_GIT_DESCRIBE=\"${SPATULA_GIT_DESCRIBE}\"")
