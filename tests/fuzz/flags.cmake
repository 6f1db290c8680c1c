# The fuzz build (GRANLAB_FUZZ=ON; scripts/fuzz.sh, docs/hardening.md): clang only. Every module
# is compiled with libFuzzer's coverage instrumentation and with ASan + UBSan (any report stops
# the fuzzer). The libraries are the shipped ones: toml++ is Debian's libtomlplusplus.so, so
# its parser is neither instrumented nor checked — the readers are fuzzed with the parser they
# run with. (Compiled from its headers with the sanitizers, toml++ 3.3 reports undefined
# behaviour of its own on some malformed documents, where the shipped library returns a parse
# error: docs/hardening.md, "Found".)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GRANLAB_FUZZ=ON needs clang for libFuzzer: configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
endif()
add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                    -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)
