# The build's layering: each target sees its own headers and those of the
# targets it links, and nothing else. A target's include root is a folder of
# the build tree (include/<target>/) holding links to its headers under their
# source folder's name, so that "planner/world.h" resolves there; no target
# has the source tree itself on its include path. An include the layering
# forbids ("sim/..." from planner/) then finds no file and fails to compile.

# spatula_header_root(TARGET SCOPE FOLDER [HEADERS h...]): the links for
# HEADERS (paths under the current source folder; default every *.h there),
# and the root on TARGET's include path with SCOPE (PUBLIC, PRIVATE,
# INTERFACE).
function(spatula_header_root target scope folder)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  if(NOT ARG_HEADERS)
    file(GLOB_RECURSE ARG_HEADERS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
         "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
  endif()
  set(root "${PROJECT_BINARY_DIR}/include/${target}")
  file(REMOVE_RECURSE "${root}")
  foreach(header IN LISTS ARG_HEADERS)
    set(link "${root}/${folder}/${header}")
    get_filename_component(link_dir "${link}" DIRECTORY)
    file(MAKE_DIRECTORY "${link_dir}")
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/${header}" "${link}" SYMBOLIC)
  endforeach()
  target_include_directories(${target} ${scope} "$<BUILD_INTERFACE:${root}>")
  set(SPATULA_HEADERS ${ARG_HEADERS} PARENT_SCOPE)
endfunction()

# spatula_library(TARGET FOLDER EXPORT_NAME NAME [HEADERS h...]): a library
# of the package. Its headers are PUBLIC (spatula_header_root), installed to
# include/spatula/FOLDER/, and the target joins the spatulaTargets export set
# as spatula::NAME (lib/cmake/spatula/spatulaConfig.cmake).
function(spatula_library target folder)
  cmake_parse_arguments(ARG "" "EXPORT_NAME" "HEADERS" ${ARGN})
  spatula_header_root(${target} PUBLIC ${folder} HEADERS ${ARG_HEADERS})
  foreach(header IN LISTS SPATULA_HEADERS)
    get_filename_component(sub_dir "${header}" DIRECTORY)
    install(FILES "${header}" DESTINATION "include/spatula/${folder}/${sub_dir}")
  endforeach()
  target_include_directories(${target} PUBLIC "$<INSTALL_INTERFACE:include/spatula>")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_EXPORT_NAME})
  add_library(spatula::${ARG_EXPORT_NAME} ALIAS ${target})
  install(TARGETS ${target} EXPORT spatulaTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
endfunction()
