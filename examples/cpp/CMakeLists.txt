# A program using the installed vbi package (docs/guide/cpp.md):
#   cmake --install build/release --prefix /opt/vbi
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=/opt/vbi
#   cmake --build build/example && build/example/crossing_example
# scripts/check_package does this against a temporary prefix and checks the output.
cmake_minimum_required(VERSION 3.25)
project(vbi_cpp_example LANGUAGES CXX)

find_package(vbi 0.1 REQUIRED)
message(STATUS "vbi ${vbi_VERSION} from ${vbi_DIR}")

add_executable(crossing_example crossing_example.cpp)
target_link_libraries(crossing_example PRIVATE vbi::vbi)
