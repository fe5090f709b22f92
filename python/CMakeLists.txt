# The Python module `vbi` (pybind11): python/vbi/ (the package) and python/vbi_module.cpp (its
# extension vbi._vbi, linked to vbi_lib). Built into ${CMAKE_BINARY_DIR}/python/vbi so that
#   PYTHONPATH=build/release/python /usr/bin/python3 -c 'import vbi'
# works from the build tree; `cmake --install BUILD --component python` puts the package into
# Debian's dist-packages of the prefix (PREFIX/lib/python3.X/dist-packages: /usr/local's is on
# Debian's sys.path). No pip: PEP 668 keeps pip out of Debian's system Python.
#
# The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE says otherwise (not
# whichever python3 comes first on PATH: a pyenv or conda one has another ABI and no
# python3-numpy).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the vbi module is built for")
endif()
find_package(Python 3.7 QUIET COMPONENTS Interpreter Development.Module)
set(vbi_python_found OFF)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)  # use the Python found above
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(vbi_python_found ON)
  endif()
endif()
option(VBI_PYTHON "Build the Python module vbi (default: ON when pybind11 is found)"
       ${vbi_python_found})
if(NOT VBI_PYTHON)
  return()
endif()
if(NOT vbi_python_found)
  message(FATAL_ERROR "VBI_PYTHON is ON but pybind11 or Python ${Python_EXECUTABLE} (with its "
                      "headers) was not found: apt-get install pybind11-dev python3-dev")
endif()
message(STATUS "vbi: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

# A static library linked into a shared module must be position-independent. So that PIC does not
# cost the command line its inlining (GCC would otherwise treat every exported function as
# interposable), the modules of vbi_lib also promise no interposition: nothing replaces their
# functions.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-semantic-interposition VBI_HAS_NO_SEMANTIC_INTERPOSITION)
get_property(vbi_modules GLOBAL PROPERTY VBI_MODULES)
foreach(module IN LISTS vbi_modules)
  set_target_properties(vbi_${module} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(VBI_HAS_NO_SEMANTIC_INTERPOSITION)
    target_compile_options(vbi_${module} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()

set(VBI_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/vbi)
pybind11_add_module(vbi_python MODULE vbi_module.cpp)
# pybind11 links the module with -flto; GCC's link-time step then warns that it runs its partitions
# one after another. -flto=auto lets it run them on the make jobserver or all cores instead.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(vbi_python PRIVATE -flto=auto)
endif()
target_link_libraries(vbi_python PRIVATE vbi_lib)
target_compile_options(vbi_python PRIVATE ${VBI_WARNINGS})
set_target_properties(vbi_python PROPERTIES OUTPUT_NAME _vbi
                                            LIBRARY_OUTPUT_DIRECTORY ${VBI_PYTHON_PACKAGE_DIR})

# The pure-Python part of the package, copied next to the extension (again whenever it changes).
set(vbi_python_sources __init__.py)
set(vbi_python_copies)
foreach(file ${vbi_python_sources})
  add_custom_command(OUTPUT ${VBI_PYTHON_PACKAGE_DIR}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/vbi/${file}
                             ${VBI_PYTHON_PACKAGE_DIR}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vbi/${file}
                     COMMENT "python/vbi/${file}")
  list(APPEND vbi_python_copies ${VBI_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(vbi_python_package ALL DEPENDS ${vbi_python_copies})
add_dependencies(vbi_python vbi_python_package)

set(VBI_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the package vbi (relative to the prefix)")
install(TARGETS vbi_python LIBRARY DESTINATION ${VBI_PYTHON_INSTALL_DIR}/vbi COMPONENT python)
install(FILES vbi/__init__.py DESTINATION ${VBI_PYTHON_INSTALL_DIR}/vbi COMPONENT python)
