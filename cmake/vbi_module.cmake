# The library's modules (docs/layers.md): one static library vbi_<name> a folder pair
# src/<name>/ + include/vbi/<name>/, with its dependencies declared. Added bottom-up from the
# top-level CMakeLists.txt:
#
#   vbi_add_module(NAME structure DEPENDS core linalg
#                  [PRIVATE_LIBRARIES target...]      third-party libraries only src/ uses
#                  [PRIVATE_INCLUDE_DIRECTORIES dir...]   generated private headers
#                  [THIRD_PARTY_INCLUDE_DIRECTORIES dir...]   searched as system headers
#                  [SOURCES file...])                 beyond src/<name>/*.cpp (generated ones)
#
# Why a module sees no header above it: the build tree holds one include root a module,
# module_include/<name>/vbi/<name> -> include/vbi/<name> (a symbolic link), and that root alone is
# the module's public include directory. A target sees its own root and those of the modules it
# links (CMake passes PUBLIC usage requirements on), so `#include "vbi/analysis/..."` in
# structure finds no such file: the layering is a compile error, not a convention. The test
# `layering_enforced` proves it; `layering_includes` (cmake/check_layering.cmake) checks that
# every #include names only the module itself or one of its declared DEPENDS, which include
# directories alone cannot (a dependency's headers may include modules further down).
#
# The installed package keeps the headers where they are (include/vbi/<name>/) and exports each
# module as vbi::<name>, with vbi::vbi linking them all (cmake/install.cmake).

include(GNUInstallDirs)
set(VBI_MODULE_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/module_include)

function(vbi_add_module)
  set(lists DEPENDS PRIVATE_LIBRARIES PRIVATE_INCLUDE_DIRECTORIES THIRD_PARTY_INCLUDE_DIRECTORIES
      SOURCES)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME" "${lists}")
  if(NOT arg_NAME)
    message(FATAL_ERROR "vbi_add_module: NAME is required")
  endif()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "vbi_add_module(${arg_NAME}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  set(name ${arg_NAME})
  set(target vbi_${name})
  foreach(dependency IN LISTS arg_DEPENDS)
    # Bottom-up order makes a cycle impossible: a module can only name one defined before it.
    if(NOT TARGET vbi_${dependency})
      message(FATAL_ERROR "vbi_add_module(${name}): DEPENDS ${dependency}, which is not a module "
                          "added before it (modules are added bottom-up, docs/layers.md)")
    endif()
  endforeach()

  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(${target} STATIC ${sources} ${arg_SOURCES})

  set(root ${VBI_MODULE_INCLUDE_ROOT}/${name})
  file(MAKE_DIRECTORY ${root}/vbi)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/include/vbi/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/vbi/${name} ${root}/vbi/${name} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${root}>"
                                              "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_include_directories(${target} PRIVATE ${arg_PRIVATE_INCLUDE_DIRECTORIES})
  # Their warnings are not ours to fix (-Wall -Wextra -Wpedantic apply to vbi's code).
  target_include_directories(${target} SYSTEM PRIVATE ${arg_THIRD_PARTY_INCLUDE_DIRECTORIES})

  list(TRANSFORM arg_DEPENDS PREPEND vbi_ OUTPUT_VARIABLE dependency_targets)
  # Eigen is part of every module's API (vector and matrix types in the headers).
  target_link_libraries(${target} PUBLIC ${dependency_targets} Eigen3::Eigen
                                  PRIVATE ${arg_PRIVATE_LIBRARIES})
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE ${VBI_WARNINGS})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(TARGET ${target} PROPERTY VBI_MODULE_DEPENDS ${arg_DEPENDS})
  set_property(GLOBAL APPEND PROPERTY VBI_MODULES ${name})
endfunction()

# The module list and each module's declared DEPENDS, for cmake/check_layering.cmake: one line a
# module, "<name>: <dependency> ...", written at generation time into <build>/layering.txt.
function(vbi_write_module_graph file)
  get_property(modules GLOBAL PROPERTY VBI_MODULES)
  set(text "")
  foreach(name IN LISTS modules)
    get_property(dependencies TARGET vbi_${name} PROPERTY VBI_MODULE_DEPENDS)
    list(JOIN dependencies " " dependencies)
    string(APPEND text "${name}: ${dependencies}\n")
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()
