# Plain C++ helpers every library may use: invariants, the joint types, the
# timed joint trajectory, atomic file writes, child processes, data files,
# the table of validated quantities, percentiles, UTF-8 checks, the CSV and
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
  xml_text.cc
  exact_tests.cc
)
spatula_library(spatula_common common EXPORT_NAME common)
target_link_libraries(spatula_common PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
# The source tree, as the last place to look for data files; only
# resources.cc is compiled with it.
set_source_files_properties(resources.cc PROPERTIES
  COMPILE_DEFINITIONS "SPATULA_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
