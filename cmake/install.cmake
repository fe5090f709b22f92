# The installed CMake package (find_package(vbi), target vbi::vbi) and the `doc` target
# (README.md, "Use it from C++"). Included once from the top-level CMakeLists.txt, after the
# modules, vbi_lib and vbi are defined.
#
#   cmake --install <build> --prefix P   installs
#     P/include/vbi/**                   the public headers, with the generated vbi/core/version.hpp
#     P/lib/libvbi_<module>.a            the library, a static archive a module (docs/layers.md),
#                                        imported as vbi::<module>; vbi::vbi links them all
#     P/bin/vbi                          the command line
#     P/lib/vbi/libvbi_mpi.so            the MPI module it loads under mpirun (when MPI was found)
#     P/lib/cmake/vbi/                   vbiConfig.cmake, vbiConfigVersion.cmake, vbiTargets.cmake
#                                        and FindCHOLMOD.cmake (used by vbiConfig.cmake)
#
# The library is installed static, as it is built: its public headers have no export macros or
# symbol-visibility control and the API (Eigen types, inline members, std containers) promises no
# ABI stability at 0.x, so a shared library would have to be rebuilt with its consumers anyway;
# static linking gives them one self-contained binary. The price is that the consumer links the
# private dependencies itself, so vbiConfig.cmake finds them (cmake/vbiConfig.cmake.in).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(vbi::vbi ALIAS vbi_lib)
set_target_properties(vbi_lib PROPERTIES EXPORT_NAME vbi)
# Each module's usage requirements name its include root in the build tree (cmake/vbi_module.cmake)
# and the installed headers in the package.

set(VBI_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/vbi)

# vbi_solvers*: the INTERFACE targets naming libvbi.a's solver libraries (CMakeLists.txt).
set(_vbi_solver_targets vbi_solvers vbi_solvers_shared)
if(TARGET vbi_solvers_static)
  list(APPEND _vbi_solver_targets vbi_solvers_static)
endif()
install(TARGETS vbi_lib ${VBI_MODULE_TARGETS} ${_vbi_solver_targets} EXPORT vbiTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS vbi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The MPI module vbi loads under mpirun (app/mpi_module.h); CMakeLists.txt compiles its path
# relative to the installed vbi into vbi.
if(TARGET vbi_mpi)
  install(TARGETS vbi_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/vbi)
endif()
install(DIRECTORY include/vbi DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/vbi/core/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vbi/core)
install(EXPORT vbiTargets NAMESPACE vbi:: FILE vbiTargets.cmake
  DESTINATION ${VBI_INSTALL_CMAKEDIR})

# vbiConfig.cmake checks that the consumer's SUNDIALS has the major version vbi was built with
# (the library is compiled against its headers).
string(REGEX MATCH "^[0-9]+" VBI_SUNDIALS_MAJOR "${SUNDIALS_VERSION}")
configure_package_config_file(cmake/vbiConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/package/vbiConfig.cmake
  INSTALL_DESTINATION ${VBI_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/package/vbiConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/package/vbiConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/package/vbiConfigVersion.cmake
  cmake/FindCHOLMOD.cmake
  DESTINATION ${VBI_INSTALL_CMAKEDIR})

# ---- API documentation: `cmake --build <build> --target doc` writes <build>/doc/html/ -----------
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(docs/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Doxygen: API documentation of include/vbi in ${CMAKE_CURRENT_BINARY_DIR}/doc/html"
    VERBATIM)
endif()
