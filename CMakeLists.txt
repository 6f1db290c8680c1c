cmake_minimum_required(VERSION 3.25)
project(granlab VERSION 0.1.0 LANGUAGES CXX)

# granlab — a DEM virtual soil laboratory (Jiang, Shen & Wang 2015 contact model).
# Each folder of src/ is one module (a static library); the dependency graph below is the
# architecture (see ARCHITECTURE.md): contact/ depends on core/ only.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANLAB_WERROR "Treat warnings as errors" ON)
option(GRANLAB_TESTS "Build the test suite" ON)
option(GRANLAB_NATIVE "Compile for this machine's CPU (-march=native: the force loop's packs of 4 lanes with AVX)" ON)
set(GRANLAB_PACK_WIDTH "" CACHE STRING "Lanes per pack in the force loop: 1, 4 or 8 (empty: 4 with AVX, 1 without)")
option(GRANLAB_WIDE_PACKS "With AVX-512 and packs of 4: the pair pass runs tables that stay in the cache on packs of 8 lanes" ON)
option(GRANLAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# The fuzz build (docs/hardening.md): every module instrumented for libFuzzer, ASan and UBSan.
if(GRANLAB_FUZZ)
  include(tests/fuzz/flags.cmake)
endif()

# Warnings only: they never change the generated code. (-Wno-psabi: the packs of core/pack.hpp
# are passed by value between inline functions only; GCC's note that a wide vector's ABI
# differs without AVX concerns calls across compilers, which never happen.)
add_library(granlab_warnings INTERFACE)
target_compile_options(granlab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wno-psabi $<$<BOOL:${GRANLAB_WERROR}>:-Werror>)

# Code generation: these flags change results, so every module and every test is built with
# the same ones (each module passes them on to whatever links it).
add_library(granlab_codegen INTERFACE)
if(GRANLAB_NATIVE)
  target_compile_options(granlab_codegen INTERFACE -march=native)
endif()
if(GRANLAB_PACK_WIDTH)
  if(NOT GRANLAB_PACK_WIDTH MATCHES "^(1|4|8)$")
    message(FATAL_ERROR "GRANLAB_PACK_WIDTH = ${GRANLAB_PACK_WIDTH}: allowed are 1, 4, 8 or empty")
  endif()
  target_compile_definitions(granlab_codegen INTERFACE GRANLAB_PACK_WIDTH=${GRANLAB_PACK_WIDTH})
endif()
if(NOT GRANLAB_WIDE_PACKS)
  target_compile_definitions(granlab_codegen INTERFACE GRANLAB_NO_WIDE_PACKS)
endif()
# No floating-point contraction: results must not depend on the compiler's FMA choices.
target_compile_options(granlab_codegen INTERFACE -ffp-contract=off)
# sqrt need not set errno (no branch around every sqrtsd); results are unchanged.
target_compile_options(granlab_codegen INTERFACE -fno-math-errno)
# Every function and loop starts on a cache line (64 bytes). Otherwise where a hot loop falls
# depends on the size of all the code linked before it, and so on unrelated changes: one
# change to another file (the thread governor) made the static benchmark 5 % slower at one
# thread and the force phase 25 % slower, with the same instructions (docs/benchmark.md,
# "Code alignment"). Results are unchanged.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(granlab_codegen INTERFACE -falign-functions=64 -falign-loops=64)
endif()

# granlab_module(NAME DEPS ...): a static library from src/NAME/*.cpp (header-only if none).
function(granlab_module NAME)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB SRCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${NAME}/*.cpp)
  if(SRCS)
    add_library(granlab_${NAME} STATIC ${SRCS})
    target_include_directories(granlab_${NAME} PUBLIC ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(granlab_${NAME} PUBLIC ${M_DEPS} granlab_codegen PRIVATE granlab_warnings)
  else()
    add_library(granlab_${NAME} INTERFACE)
    target_include_directories(granlab_${NAME} INTERFACE ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(granlab_${NAME} INTERFACE ${M_DEPS} granlab_codegen)
  endif()
  # The declared graph, read by the test that checks it against the includes (tests/architecture).
  list(JOIN M_DEPS " " deps)
  file(APPEND ${CMAKE_BINARY_DIR}/module_graph.txt "${NAME}: ${deps}\n")
endfunction()

file(WRITE ${CMAKE_BINARY_DIR}/module_graph.txt "")
# The architecture: module -> what it may use. These edges are exactly the includes
# (tests/architecture/module_graph_test.cpp fails on an include that is not declared here, and on
# a declared edge that no include uses).
granlab_module(core)
granlab_module(contact DEPS granlab_core)
granlab_module(theory)
granlab_module(io DEPS granlab_core granlab_contact fmt::fmt PkgConfig::TOMLPP
               nlohmann_json::nlohmann_json)
granlab_module(neighbour DEPS granlab_core OpenMP::OpenMP_CXX)
granlab_module(walls DEPS granlab_core)
granlab_module(integration DEPS granlab_core)
granlab_module(measurements DEPS granlab_core)
granlab_module(engine DEPS granlab_core granlab_contact granlab_neighbour granlab_walls
               granlab_integration OpenMP::OpenMP_CXX)
granlab_module(probe DEPS granlab_core granlab_contact granlab_io fmt::fmt)
granlab_module(lab DEPS granlab_core granlab_contact granlab_engine granlab_measurements granlab_io
               fmt::fmt OpenMP::OpenMP_CXX)
granlab_module(runs DEPS granlab_core granlab_lab granlab_engine granlab_measurements granlab_io
               fmt::fmt PkgConfig::TOMLPP OpenMP::OpenMP_CXX)
granlab_module(analysis DEPS granlab_core granlab_measurements granlab_io fmt::fmt PkgConfig::TOMLPP)
granlab_module(cli DEPS granlab_core granlab_engine granlab_lab granlab_runs granlab_probe
               granlab_theory granlab_io granlab_analysis CLI11::CLI11 fmt::fmt OpenMP::OpenMP_CXX)

add_executable(granlab src/main.cpp)
target_link_libraries(granlab PRIVATE granlab_cli granlab_warnings)
# The figure scripts are found next to the binary's source tree.
target_compile_definitions(granlab_cli PRIVATE GRANLAB_PYTHON_DIR="${CMAKE_SOURCE_DIR}/python")

if(GRANLAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
