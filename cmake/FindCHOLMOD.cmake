# FindCHOLMOD
# -----------
# Debian 12's SuiteSparse 5.12 ships no CMake configuration, so find CHOLMOD and the libraries it
# links against ourselves.  Defines the imported target CHOLMOD::CHOLMOD and CHOLMOD_FOUND,
# CHOLMOD_INCLUDE_DIR, CHOLMOD_LIBRARIES, CHOLMOD_VERSION.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
foreach(part amd camd colamd ccolamd suitesparseconfig)
  string(TOUPPER ${part} PART)
  find_library(CHOLMOD_${PART}_LIBRARY ${part})
  list(APPEND _cholmod_parts CHOLMOD_${PART}_LIBRARY)
endforeach()

if(CHOLMOD_INCLUDE_DIR AND EXISTS "${CHOLMOD_INCLUDE_DIR}/cholmod_core.h")
  file(STRINGS "${CHOLMOD_INCLUDE_DIR}/cholmod_core.h" _cholmod_version_lines
       REGEX "#define CHOLMOD_(MAIN|SUB)_VERSION")
  string(REGEX REPLACE ".*MAIN_VERSION ([0-9]+).*" "\\1" _major "${_cholmod_version_lines}")
  string(REGEX REPLACE ".*SUB_VERSION ([0-9]+).*" "\\1" _minor "${_cholmod_version_lines}")
  set(CHOLMOD_VERSION "${_major}.${_minor}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD
  REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR ${_cholmod_parts}
  VERSION_VAR CHOLMOD_VERSION)

if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  set(CHOLMOD_LIBRARIES ${CHOLMOD_LIBRARY} ${CHOLMOD_AMD_LIBRARY} ${CHOLMOD_CAMD_LIBRARY}
      ${CHOLMOD_COLAMD_LIBRARY} ${CHOLMOD_CCOLAMD_LIBRARY} ${CHOLMOD_SUITESPARSECONFIG_LIBRARY})
  add_library(CHOLMOD::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CHOLMOD_AMD_LIBRARY};${CHOLMOD_CAMD_LIBRARY};${CHOLMOD_COLAMD_LIBRARY};${CHOLMOD_CCOLAMD_LIBRARY};${CHOLMOD_SUITESPARSECONFIG_LIBRARY}")
endif()
# SuiteSparseQR (the modal analysis of fine meshes factorises the stiffness root G by QR).
find_library(CHOLMOD_SPQR_LIBRARY spqr)
if(CHOLMOD_FOUND AND CHOLMOD_SPQR_LIBRARY AND NOT TARGET CHOLMOD::SPQR)
  add_library(CHOLMOD::SPQR UNKNOWN IMPORTED)
  set_target_properties(CHOLMOD::SPQR PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_SPQR_LIBRARY}"
    INTERFACE_LINK_LIBRARIES CHOLMOD::CHOLMOD)
endif()

# The same libraries as static archives, with the reference BLAS/LAPACK and the Fortran runtime
# they need (METIS has no archive in Debian and stays shared). CHOLMOD_STATIC_LIBRARIES is empty
# unless all are found.
set(CHOLMOD_STATIC_LIBRARIES "")
set(_cholmod_static_ok TRUE)
string(REGEX MATCH "^[0-9]+" _cholmod_gcc_major "${CMAKE_CXX_COMPILER_VERSION}")
set(_cholmod_gcc_dirs /usr/lib/gcc/${CMAKE_LIBRARY_ARCHITECTURE}/${_cholmod_gcc_major})
foreach(part spqr cholmod ccolamd camd colamd amd suitesparseconfig lapack blas gfortran quadmath)
  string(TOUPPER ${part} PART)
  find_library(CHOLMOD_${PART}_STATIC_LIBRARY NAMES lib${part}.a HINTS ${_cholmod_gcc_dirs})
  mark_as_advanced(CHOLMOD_${PART}_STATIC_LIBRARY)
  if(CHOLMOD_${PART}_STATIC_LIBRARY)
    list(APPEND CHOLMOD_STATIC_LIBRARIES ${CHOLMOD_${PART}_STATIC_LIBRARY})
  else()
    set(_cholmod_static_ok FALSE)
  endif()
endforeach()
find_library(CHOLMOD_METIS_LIBRARY NAMES metis libmetis.so.5)
mark_as_advanced(CHOLMOD_METIS_LIBRARY)
if(_cholmod_static_ok AND CHOLMOD_METIS_LIBRARY)
  list(APPEND CHOLMOD_STATIC_LIBRARIES ${CHOLMOD_METIS_LIBRARY} m)
else()
  set(CHOLMOD_STATIC_LIBRARIES "")
endif()
mark_as_advanced(CHOLMOD_SPQR_LIBRARY CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY ${_cholmod_parts})
