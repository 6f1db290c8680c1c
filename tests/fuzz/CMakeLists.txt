# The libFuzzer targets (GRANLAB_FUZZ=ON with clang; scripts/fuzz.sh): fuzz_<target> for each
# reader, from the same entry functions (targets.hpp) that the regular suite's test_fuzz replays
# over the seed corpus and the regression inputs; fuzz_seeds writes the seeds made at run time.
file(GLOB FUZZ_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FUZZ_SRCS EXCLUDE REGEX "_test\\.cpp$")
add_library(granlab_fuzz_targets STATIC ${FUZZ_SRCS})
target_link_libraries(granlab_fuzz_targets PUBLIC granlab_runs granlab_probe granlab_engine granlab_io
                      PRIVATE granlab_warnings)

foreach(target config campaign packing probe_path checkpoint checkpoint_payload)
  add_executable(fuzz_${target} main/fuzz_main.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE GRANLAB_FUZZ_ENTRY=fuzz_${target})
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE granlab_fuzz_targets granlab_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(fuzz_seeds main/make_seeds.cpp)
target_include_directories(fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fuzz_seeds PRIVATE granlab_fuzz_targets granlab_warnings)
