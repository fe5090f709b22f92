cmake_minimum_required(VERSION 3.25)
project(vbi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(VBI_BUILD_TESTS "Build the unit tests and validation cases" ON)
option(VBI_BUILD_BENCHMARKS "Build the Google Benchmark drivers" ON)

# ---- dependencies (all Debian 12 packages; scripts/deps installs them) --------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)                       # cmake/FindCHOLMOD.cmake
if(NOT TARGET CHOLMOD::SPQR)
  message(FATAL_ERROR "vbi needs SuiteSparseQR (libspqr, Debian's libsuitesparse-dev)")
endif()
# SUNDIALS' version file accepts only its own major version, so ask for none and check the range
# here: 6.4 or later, 6.x or 7.x (src/time/sundials_compat.hpp handles the differences).
find_package(SUNDIALS REQUIRED COMPONENTS ida cvode nvecserial)
if(SUNDIALS_VERSION VERSION_LESS 6.4 OR NOT SUNDIALS_VERSION VERSION_LESS 8)
  message(FATAL_ERROR "vbi needs SUNDIALS 6.4 or later 6.x, or 7.x; found ${SUNDIALS_VERSION}")
endif()
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)
# The spectra store of studies (io/hdf5_store): HDF5's C library, Debian's serial build.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)  # the kept histories' chunks are deflated on the run's threads
# MPI for `mpirun -n N vbi study` (app/mpi_driver); built when found (Debian: libopenmpi-dev),
# VBI_MPI=OFF leaves it out (then `vbi study` under mpirun refuses to run). vbi does not link MPI:
# the MPI calls are in a small module, libvbi_mpi.so (app/mpi_module.c), that vbi loads only when
# an MPI launcher started it (Open MPI and its ~30 shared libraries cost ~10 ms of every start).
option(VBI_MPI "Build the MPI scheduler of vbi study when MPI is found" ON)
if(VBI_MPI)
  find_package(MPI COMPONENTS C)
endif()

# The commit of the source, for the provenance in manifest.json: vbi::git_commit(), written at
# every build by cmake/git_commit.cmake (the target vbi_git_commit; the file changes only with the
# commit), and once here so that it exists before the first build.
set(VBI_GIT_COMMIT_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated_private/git_commit.cpp)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                -DOUTPUT=${VBI_GIT_COMMIT_SOURCE} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake)
add_custom_target(vbi_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUTPUT=${VBI_GIT_COMMIT_SOURCE} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${VBI_GIT_COMMIT_SOURCE}
  COMMENT "vbi: the git commit of the source" VERBATIM)

# The warnings of vbi's own code (the modules, the command line, tests, benchmarks, the Python
# module); third-party include directories are searched as system headers. A clean build prints
# none: VBI_WERROR (scripts/test turns it on) makes a new one fail the build.
set(VBI_WARNINGS -Wall -Wextra -Wpedantic)
option(VBI_WERROR "Treat warnings in vbi's own code as errors" OFF)
if(VBI_WERROR)
  list(APPEND VBI_WARNINGS -Werror)
endif()

# ---- how executables link the solver libraries (process start; benchmarks/README.md) -----------
# Half the instructions of a `vbi --version` went to the dynamic loader's symbol lookups in
# CHOLMOD's dependency chain (LAPACK, BLAS, libgfortran), SUNDIALS, Boost and libstdc++. A target
# with the property VBI_STATIC_LINK set links those as static archives instead (the shared
# METIS stays); libraries like the Python module keep the shared ones (Debian's archives are not
# position-independent). Linked statically, BLAS is Debian's reference BLAS: CHOLMOD's supernodal
# path is the only caller, and the beams' banded matrices take the simplicial path at every size.
option(VBI_STATIC_SOLVERS "Link the vbi executable against static solver libraries" ON)
find_library(VBI_BOOST_PROGRAM_OPTIONS_STATIC NAMES libboost_program_options.a)
mark_as_advanced(VBI_BOOST_PROGRAM_OPTIONS_STATIC)
# HDF5 too: Debian's shared libhdf5 brings libcurl and its TLS and Kerberos chain (~25 libraries,
# for the S3 driver vbi never uses); the static archive needs only libsz and libz.
get_filename_component(vbi_hdf5_dir "${HDF5_C_LIBRARY_hdf5}" DIRECTORY)
find_library(VBI_HDF5_STATIC NAMES libhdf5.a libhdf5_serial.a HINTS ${vbi_hdf5_dir} NO_DEFAULT_PATH)
find_library(VBI_SZIP_LIBRARY NAMES sz)
find_library(VBI_ZLIB_LIBRARY NAMES z)
mark_as_advanced(VBI_HDF5_STATIC VBI_SZIP_LIBRARY VBI_ZLIB_LIBRARY)
if(VBI_HDF5_STATIC AND VBI_SZIP_LIBRARY AND VBI_ZLIB_LIBRARY)
  set(VBI_HDF5_STATIC_LIBRARIES ${VBI_HDF5_STATIC} ${VBI_SZIP_LIBRARY} ${VBI_ZLIB_LIBRARY}
      ${CMAKE_DL_LIBS} m)
endif()
add_library(vbi_solvers_shared INTERFACE)
target_link_libraries(vbi_solvers_shared INTERFACE CHOLMOD::SPQR CHOLMOD::CHOLMOD SUNDIALS::ida
                      SUNDIALS::nvecserial Boost::program_options HDF5::HDF5)
add_library(vbi_solvers INTERFACE)
if(VBI_STATIC_SOLVERS AND CHOLMOD_STATIC_LIBRARIES AND TARGET SUNDIALS::ida_static AND
   TARGET SUNDIALS::nvecserial_static AND VBI_BOOST_PROGRAM_OPTIONS_STATIC AND
   VBI_HDF5_STATIC_LIBRARIES)
  add_library(vbi_solvers_static INTERFACE)
  target_include_directories(vbi_solvers_static INTERFACE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(vbi_solvers_static INTERFACE SUNDIALS::ida_static
                        SUNDIALS::nvecserial_static ${VBI_BOOST_PROGRAM_OPTIONS_STATIC}
                        ${CHOLMOD_STATIC_LIBRARIES} ${VBI_HDF5_STATIC_LIBRARIES})
  target_link_options(vbi_solvers_static INTERFACE -static-libstdc++ -static-libgcc)
  target_link_libraries(vbi_solvers INTERFACE
    "$<IF:$<BOOL:$<TARGET_PROPERTY:VBI_STATIC_LINK>>,$<TARGET_NAME:vbi_solvers_static>,$<TARGET_NAME:vbi_solvers_shared>>")
else()
  if(VBI_STATIC_SOLVERS)
    message(STATUS "vbi: not every static solver library was found; linking shared ones")
  endif()
  target_link_libraries(vbi_solvers INTERFACE vbi_solvers_shared)
endif()

configure_file(include/vbi/core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/vbi/core/version.hpp @ONLY)
# The bridge table of bridge.preset, compiled in (a private header of src/io).
file(READ data/bridges.csv VBI_BRIDGE_TABLE_CSV)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/bridges.csv)
configure_file(src/io/bridge_table_data.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated_private/io/bridge_table_data.hpp @ONLY)

# The multibody vehicle presets (data/vehicles/<name>.ini, the format of vehicle.file), compiled in
# (a private header of src/vehicle).
file(GLOB VBI_VEHICLE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/vehicles/*.ini)
list(SORT VBI_VEHICLE_FILES)
set(VBI_VEHICLE_PRESETS "")
foreach(vehicle_file IN LISTS VBI_VEHICLE_FILES)
  get_filename_component(vehicle_name ${vehicle_file} NAME_WE)
  file(READ ${vehicle_file} vehicle_text)
  string(APPEND VBI_VEHICLE_PRESETS "    {\"${vehicle_name}\", R\"vbi_ini(${vehicle_text})vbi_ini\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${vehicle_file})
endforeach()
configure_file(src/vehicle/vehicle_files_data.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated_private/vehicle/vehicle_files_data.hpp @ONLY)

# ---- the library: one static library a module, dependencies declared (docs/layers.md) ------------
# Bottom-up; a module sees only its own headers and those of the modules it links, so an include
# against the layering is a compile error (cmake/vbi_module.cmake). vbi_lib links them all.
include(cmake/vbi_module.cmake)
# The headers of the solver libraries (the link items of vbi_solvers may be archives without
# usage requirements).
set(VBI_CHOLMOD_INCLUDE_DIRS ${CHOLMOD_INCLUDE_DIR})
set(VBI_SUNDIALS_INCLUDE_DIRS $<TARGET_PROPERTY:SUNDIALS::ida,INTERFACE_INCLUDE_DIRECTORIES>)
set(VBI_IO_INCLUDE_DIRS ${HDF5_C_INCLUDE_DIRS}
    $<TARGET_PROPERTY:Boost::program_options,INTERFACE_INCLUDE_DIRECTORIES>)

vbi_add_module(NAME core SOURCES ${VBI_GIT_COMMIT_SOURCE})
add_dependencies(vbi_core vbi_git_commit)
# vbi/core/version.hpp, configured above.
target_include_directories(vbi_core PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>")
vbi_add_module(NAME linalg DEPENDS core
               PRIVATE_LIBRARIES vbi_solvers  # CHOLMOD
               THIRD_PARTY_INCLUDE_DIRECTORIES ${VBI_CHOLMOD_INCLUDE_DIRS})
vbi_add_module(NAME signal DEPENDS core)
vbi_add_module(NAME road DEPENDS core)
vbi_add_module(NAME structure DEPENDS core linalg
               PRIVATE_LIBRARIES vbi_solvers  # CHOLMOD, SuiteSparseQR (modal operators)
               THIRD_PARTY_INCLUDE_DIRECTORIES ${VBI_CHOLMOD_INCLUDE_DIRS})
# vehicle.file's parser reads INI text with Boost.Program_options (docs/layers.md: the one module
# below io that does).
vbi_add_module(NAME vehicle DEPENDS core linalg
               PRIVATE_LIBRARIES vbi_solvers
               THIRD_PARTY_INCLUDE_DIRECTORIES ${VBI_IO_INCLUDE_DIRS}
               PRIVATE_INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR}/generated_private/vehicle)
vbi_add_module(NAME time DEPENDS core linalg
               PRIVATE_LIBRARIES vbi_solvers  # SUNDIALS IDA
               THIRD_PARTY_INCLUDE_DIRECTORIES ${VBI_SUNDIALS_INCLUDE_DIRS})
vbi_add_module(NAME coupling DEPENDS core linalg structure vehicle road time)
# The fused step's sweeps run AVX2 and AVX-512 kernels chosen at run time; they must give the bits
# of the portable passes, so no product and sum may be contracted into an FMA there (GCC would
# contract by default once AVX-512 makes FMA available).
set_source_files_properties(src/coupling/band_bridge_solver_sweeps.cpp PROPERTIES
  COMPILE_OPTIONS -ffp-contract=off)
# What a crossing records (probes, rows, the deck response), read from the coupled systems.
vbi_add_module(NAME recording DEPENDS core linalg structure vehicle road time coupling)
# The fused step of large bridges (src/large_bridge/): an integrator of its own over the coupled
# system's solve in parts. Optional: without it a crossing takes the integrators' own passes at any
# size (the same results to rounding, about 1.4 times as long a step at 10^6 DOFs).
option(VBI_LARGE_BRIDGE "Build the fused step of large bridges (module large_bridge)" ON)
set(VBI_ANALYSIS_DEPENDS core linalg signal road structure vehicle time coupling recording)
if(VBI_LARGE_BRIDGE)
  vbi_add_module(NAME large_bridge DEPENDS core linalg structure time coupling)
  list(APPEND VBI_ANALYSIS_DEPENDS large_bridge)
endif()
vbi_add_module(NAME analysis DEPENDS ${VBI_ANALYSIS_DEPENDS}
               PRIVATE_LIBRARIES OpenMP::OpenMP_CXX)
if(VBI_LARGE_BRIDGE)
  target_compile_definitions(vbi_analysis PRIVATE VBI_LARGE_BRIDGE=1)
endif()
vbi_add_module(NAME io DEPENDS core signal road structure vehicle time recording analysis
               PRIVATE_LIBRARIES vbi_solvers OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                                 ZLIB::ZLIB  # HDF5, Boost.Program_options, nlohmann_json, zlib
               THIRD_PARTY_INCLUDE_DIRECTORIES ${VBI_IO_INCLUDE_DIRS}
               PRIVATE_INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR}/generated_private/io)

# Everything below the command line, for the executables, the tests and find_package(vbi).
add_library(vbi_lib INTERFACE)
get_property(VBI_MODULES GLOBAL PROPERTY VBI_MODULES)
list(TRANSFORM VBI_MODULES PREPEND vbi_ OUTPUT_VARIABLE VBI_MODULE_TARGETS)
target_link_libraries(vbi_lib INTERFACE ${VBI_MODULE_TARGETS})
vbi_write_module_graph(${CMAKE_CURRENT_BINARY_DIR}/layering.txt)

# ---- the command line -----------------------------------------------------------------------------
file(GLOB VBI_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(vbi ${VBI_APP_SOURCES})
target_link_libraries(vbi PRIVATE vbi_lib vbi_solvers)  # Boost.Program_options: command_line.cpp
set_target_properties(vbi PROPERTIES VBI_STATIC_LINK ON)
target_link_libraries(vbi PRIVATE ${CMAKE_DL_LIBS})  # dlopen of the MPI module
if(MPI_C_FOUND)
  # The MPI module: next to vbi in the build tree, in <libdir>/vbi when installed (the path from
  # the installed vbi to it is compiled in, relative, so an installed tree can be moved).
  add_library(vbi_mpi MODULE src/app/mpi_module.c)
  target_link_libraries(vbi_mpi PRIVATE MPI::MPI_C)
  target_include_directories(vbi_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/app)
  set_target_properties(vbi_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                        C_VISIBILITY_PRESET hidden)
  add_dependencies(vbi vbi_mpi)
  include(GNUInstallDirs)
  file(RELATIVE_PATH vbi_mpi_module_from_bin ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/vbi/libvbi_mpi.so)
  target_compile_definitions(vbi PRIVATE VBI_HAVE_MPI=1
    VBI_MPI_MODULE_INSTALLED="${vbi_mpi_module_from_bin}")
endif()
target_compile_options(vbi PRIVATE ${VBI_WARNINGS})

include(cmake/install.cmake)  # cmake --install, find_package(vbi), vbi::vbi, the `doc` target
add_subdirectory(python)  # the Python module vbi (option VBI_PYTHON; python/CMakeLists.txt)

# ---- tests ------------------------------------------------------------------------------------------
if(VBI_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
  add_library(vbi_catch_main OBJECT tests/catch_main.cpp)
  target_link_libraries(vbi_catch_main PUBLIC Catch2::Catch2)

  file(GLOB_RECURSE VBI_TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp)
  if(NOT VBI_LARGE_BRIDGE)
    list(FILTER VBI_TEST_SOURCES EXCLUDE REGEX "/tests/large_bridge/")
  endif()
  add_executable(vbi_tests ${VBI_TEST_SOURCES} $<TARGET_OBJECTS:vbi_catch_main>)
  target_link_libraries(vbi_tests PRIVATE vbi_lib Catch2::Catch2)
  target_compile_options(vbi_tests PRIVATE ${VBI_WARNINGS})
  target_compile_definitions(vbi_tests PRIVATE VBI_EXECUTABLE="$<TARGET_FILE:vbi>"
    VBI_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(vbi_tests vbi)
  catch_discover_tests(vbi_tests EXTRA_ARGS -w NoTests PROPERTIES LABELS unit)

  # The layering (docs/layers.md): every #include names the module itself or a declared
  # dependency; an include against the graph does not compile (a source compiled as part of
  # structure or time that includes a header above it fails with "No such file"; the control,
  # structure including linalg, compiles). The probes are built on demand by the tests only.
  add_test(NAME layering_includes
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DGRAPH=${CMAKE_CURRENT_BINARY_DIR}/layering.txt
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
  set_tests_properties(layering_includes PROPERTIES LABELS unit)
  foreach(probe IN ITEMS structure:analysis:history_table time:coupling:traffic
                         structure:linalg:band)
    string(REPLACE ":" ";" probe "${probe}")
    list(GET probe 0 module)
    list(GET probe 1 included)
    list(GET probe 2 header)
    set(probe_target layering_${module}_includes_${included})
    add_library(${probe_target} OBJECT EXCLUDE_FROM_ALL
                tests/layering/${module}_includes_${included}.cpp)
    target_link_libraries(${probe_target} PRIVATE vbi_${module})
    target_compile_options(${probe_target} PRIVATE ${VBI_WARNINGS})
    add_test(NAME layering_enforced:${module}_includes_${included}
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_CURRENT_BINARY_DIR} --target ${probe_target})
    get_target_property(allowed vbi_${module} VBI_MODULE_DEPENDS)
    if(included IN_LIST allowed)
      set_tests_properties(layering_enforced:${module}_includes_${included} PROPERTIES
        LABELS unit RESOURCE_LOCK vbi_build_tree)
    else()
      # The compiler's message in English whatever the user's locale.
      set_tests_properties(layering_enforced:${module}_includes_${included} PROPERTIES
        LABELS unit RESOURCE_LOCK vbi_build_tree ENVIRONMENT LC_ALL=C
        PASS_REGULAR_EXPRESSION "vbi/${included}/${header}\\.hpp: No such file or directory")
    endif()
  endforeach()

  # Hostile inputs against the binary (docs/guide/reliability.md): every case a clear one-line error.
  add_test(NAME hostile_inputs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/hostile/run_hostile_inputs.sh $<TARGET_FILE:vbi>)
  set_tests_properties(hostile_inputs PROPERTIES LABELS hostile TIMEOUT 900)

  # Studies split across processes, parts and machines give the same bytes as one process
  # (tests/cluster/, docs/guide/scale_out.md); Slurm: scripts/slurm_test.
  add_test(NAME study_split_identity
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/cluster/study_identity.sh $<TARGET_FILE:vbi>)
  set_tests_properties(study_split_identity PROPERTIES LABELS cluster TIMEOUT 600)
  if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
    add_test(NAME study_mpi_identity
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/cluster/mpi_identity.sh $<TARGET_FILE:vbi>
                     ${MPIEXEC_EXECUTABLE})
    set_tests_properties(study_mpi_identity PROPERTIES LABELS mpi TIMEOUT 600)
  endif()
  add_test(NAME slurm_example
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_test $<TARGET_FILE:vbi>)
  # Its own Slurm daemons on fixed ports: never two at once.
  set_tests_properties(slurm_example PROPERTIES LABELS cluster TIMEOUT 600 RUN_SERIAL TRUE)

  # The whole process of the damage study and the seed plan, CPU a crossing (the study targets of
  # benchmarks/README.md; fails only at twice a target: benchmarks/study_process_cpu.sh). Alone:
  # it measures time.
  add_test(NAME study_process_cpu
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/study_process_cpu.sh $<TARGET_FILE:vbi>)
  set_tests_properties(study_process_cpu PROPERTIES LABELS benchmark TIMEOUT 300 RUN_SERIAL TRUE)

  # Every single-crossing example of examples/ runs as written (docs/guide).
  add_test(NAME examples_run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/app/run_examples.sh $<TARGET_FILE:vbi>)
  set_tests_properties(examples_run PROPERTIES LABELS unit TIMEOUT 300)

  # The docs cannot drift: the numbers README.md and docs/guide quote are what the examples
  # produce (scripts/doc_numbers, between `numbers` markers), and every relative link and anchor
  # of the documents resolves (scripts/check_links).
  add_test(NAME doc_numbers
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/doc_numbers --check $<TARGET_FILE:vbi>)
  set_tests_properties(doc_numbers PROPERTIES LABELS docs TIMEOUT 300)
  add_test(NAME doc_links COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_links)
  set_tests_properties(doc_links PROPERTIES LABELS docs TIMEOUT 60)
  # The front doors stay front doors: README.md at most 250 lines, benchmarks/README.md 400.
  add_test(NAME doc_lengths
           COMMAND sh -c "test $(wc -l < README.md) -le 250 && test $(wc -l < benchmarks/README.md) -le 400"
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(doc_lengths PROPERTIES LABELS docs TIMEOUT 60)

  # The study figures from a small study (scripts/plot_study.py, Debian's matplotlib).
  add_test(NAME plot_study
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/app/run_plot_study.sh $<TARGET_FILE:vbi>)
  set_tests_properties(plot_study PROPERTIES LABELS plots TIMEOUT 300)

  # Verification against analytical and independent solutions: one folder a case, each a
  # Catch2 file *_validation.cpp; shared references in validation/common/. CTest label
  # `validation`; cases tagged [long] get the label `long` instead (CI runs them, inner loops
  # can skip them with `ctest -LE long`).
  file(GLOB_RECURSE VBI_VALIDATION_SOURCES CONFIGURE_DEPENDS validation/*_validation.cpp)
  if(VBI_VALIDATION_SOURCES)
    add_executable(vbi_validation ${VBI_VALIDATION_SOURCES} $<TARGET_OBJECTS:vbi_catch_main>)
    target_include_directories(vbi_validation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/validation)
    # validation/common/modal_vbi_reference.hpp: CVODE on a serial N_Vector, dense SUNMatrix and
    # SUNLinearSolver (both in libsundials_cvode).
    target_link_libraries(vbi_validation PRIVATE vbi_lib Catch2::Catch2 SUNDIALS::cvode
      SUNDIALS::nvecserial)
    target_compile_options(vbi_validation PRIVATE ${VBI_WARNINGS})
    target_compile_definitions(vbi_validation PRIVATE VBI_EXECUTABLE="$<TARGET_FILE:vbi>"
      VBI_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_dependencies(vbi_validation vbi)
    catch_discover_tests(vbi_validation TEST_SPEC "~[long]" EXTRA_ARGS -w NoTests PROPERTIES LABELS validation)
    catch_discover_tests(vbi_validation TEST_SPEC "[long]" TEST_PREFIX "long:" EXTRA_ARGS -w NoTests
      PROPERTIES LABELS long)
  endif()
endif()

# ---- benchmarks -----------------------------------------------------------------------------------
if(VBI_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB VBI_BENCHMARK_SOURCES CONFIGURE_DEPENDS benchmarks/*_benchmark.cpp)
  foreach(source ${VBI_BENCHMARK_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE vbi_lib benchmark::benchmark)
    target_compile_options(${name} PRIVATE ${VBI_WARNINGS})
  endforeach()
  file(GLOB VBI_DRIVER_SOURCES CONFIGURE_DEPENDS benchmarks/*_driver.cpp)
  if(NOT VBI_LARGE_BRIDGE)
    list(FILTER VBI_DRIVER_SOURCES EXCLUDE REGEX "/large_bridge_driver\\.cpp$")
  endif()
  foreach(source ${VBI_DRIVER_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/validation)
    target_link_libraries(${name} PRIVATE vbi_lib)
    target_compile_options(${name} PRIVATE ${VBI_WARNINGS})
  endforeach()
endif()

# ---- fuzz targets (clang + libFuzzer; scripts/fuzz, the `fuzz` preset) ---------------------------
option(VBI_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(VBI_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VBI_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  # The library with coverage instrumentation for libFuzzer, and AddressSanitizer.
  foreach(module_target IN LISTS VBI_MODULE_TARGETS)
    target_compile_options(${module_target} PRIVATE -fsanitize=fuzzer-no-link,address)
  endforeach()
  file(GLOB VBI_FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/fuzz_*.cpp)
  foreach(source ${VBI_FUZZ_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE vbi_lib)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address)
  endforeach()
endif()
