# Checks every #include of the library's modules against the declared module graph
# (docs/layers.md): a file of module M may include its own module's headers and those of the
# modules M declares in DEPENDS (vbi_add_module, cmake/vbi_module.cmake), nothing else. The
# include directories already refuse a header above M; this also refuses a module M does not
# declare although a dependency brings it in (io naming a coupling header), and relative paths
# into another module's src/ folder, which no include directory governs.
#
#   cmake -DSOURCE_DIR=<repository> -DGRAPH=<build>/layering.txt -P cmake/check_layering.cmake
#
# It also checks the rule that only io/ (and the command line, not a module) touches files,
# Boost.Program_options or the terminal: <fstream>, <iostream>, <filesystem> and
# boost/program_options appear in no other module, but for the exceptions listed below
# (docs/layers.md).
#
# Prints every offending line; fails if there is one.
cmake_minimum_required(VERSION 3.25)
if(NOT SOURCE_DIR OR NOT GRAPH)
  message(FATAL_ERROR "check_layering: give -DSOURCE_DIR=<repository> -DGRAPH=<build>/layering.txt")
endif()
file(STRINGS ${GRAPH} graph_lines)
set(modules "")
foreach(line IN LISTS graph_lines)
  if(NOT line MATCHES "^([a-z_0-9]+):(.*)$")
    message(FATAL_ERROR "check_layering: ${GRAPH}: not '<module>: <dependency> ...': ${line}")
  endif()
  set(module ${CMAKE_MATCH_1})
  string(STRIP "${CMAKE_MATCH_2}" dependencies)
  separate_arguments(dependencies UNIX_COMMAND "${dependencies}")
  list(APPEND modules ${module})
  set(dependencies_of_${module} ${dependencies})
endforeach()
if(NOT modules)
  message(FATAL_ERROR "check_layering: ${GRAPH} lists no module")
endif()

set(file_modules io)
set(file_exceptions
    src/core/data_file.cpp          # whether a data file is a regular file of sane size, for the
                                    # readers of io and vehicle
    src/vehicle/multibody_file.cpp  # vehicle.file's INI reader (docs/layers.md)
    src/core/xy_file.cpp            # the two-column CSV of road.file and of the factor and speed
                                    # profiles, read where their keys are declared
)
set(file_headers_regex "[<\"](fstream|iostream|filesystem|boost/program_options[^>\"]*)[>\"]")

set(problems 0)
set(checked 0)
foreach(module IN LISTS modules)
  file(GLOB_RECURSE files LIST_DIRECTORIES false
       ${SOURCE_DIR}/include/vbi/${module}/* ${SOURCE_DIR}/src/${module}/*)
  foreach(file IN LISTS files)
    if(NOT file MATCHES "\\.(hpp|cpp|h|c|inc|in)$")
      continue()
    endif()
    math(EXPR checked "${checked} + 1")
    file(RELATIVE_PATH shown ${SOURCE_DIR} ${file})
    file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include")
    foreach(include IN LISTS includes)
      # The module an include names: vbi/<m>/..., a path through src/<m>/, or ../<m>/ from a
      # module folder (both src/<module>/ and include/vbi/<module>/ are one level below it).
      set(named "")
      if(include MATCHES "[\"<](.*/)?vbi/([a-z_0-9]+)/")
        set(named ${CMAKE_MATCH_2})
      elseif(include MATCHES "[\"<](.*/)?src/([a-z_0-9]+)/")
        set(named ${CMAKE_MATCH_2})
      elseif(include MATCHES "\"\\.\\./([a-z_0-9]+)/")
        set(named ${CMAKE_MATCH_1})
      endif()
      if(include MATCHES "${file_headers_regex}" AND NOT module IN_LIST file_modules AND
         NOT shown IN_LIST file_exceptions)
        message("${shown}: ${include}: only io touches files, Boost.Program_options or the "
                "terminal (docs/layers.md)")
        math(EXPR problems "${problems} + 1")
      endif()
      # A module this build leaves out (an option, e.g. large_bridge): the includes of it stand
      # behind its #ifdef, and the builds that have it check them.
      if(named AND NOT named IN_LIST modules AND IS_DIRECTORY ${SOURCE_DIR}/include/vbi/${named})
        continue()
      endif()
      if(named AND NOT named STREQUAL module AND NOT named IN_LIST dependencies_of_${module})
        list(JOIN dependencies_of_${module} " " declared)
        message("${shown}: ${include}: module ${module} does not depend on ${named} "
                "(DEPENDS ${declared})")
        math(EXPR problems "${problems} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()
list(LENGTH modules n_modules)
if(problems GREATER 0)
  message(FATAL_ERROR "check_layering: ${problems} include(s) against the layering (docs/layers.md)")
endif()
message("check_layering: ${checked} files of ${n_modules} modules include only what they "
        "declare")
