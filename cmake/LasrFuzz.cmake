# LasrFuzz.cmake — option LASR_FUZZ: the libFuzzer target fuzz_scenario (tests/fuzz/),
# which feeds arbitrary bytes to the scenario loader and its validation.
#
# Needs clang (C and C++: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++) and
# its libFuzzer runtime (Debian: libclang-rt-14-dev).  Every target is compiled with
# -fsanitize=fuzzer-no-link (coverage feedback from the library, not only the target)
# plus ASan and UBSan; only fuzz_scenario links the libFuzzer main.  Run it as in
# README.md "Hardening"; tests/fault/test_fuzz_scenario.sh builds and runs it for a
# bounded time.
option(LASR_FUZZ "Build the libFuzzer target fuzz_scenario (clang only)" OFF)

if(LASR_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LASR_FUZZ needs clang for C and C++ "
                        "(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(_lasr_fuzz_san -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(-fsanitize=fuzzer-no-link ${_lasr_fuzz_san} -fno-omit-frame-pointer -g)
  add_link_options(${_lasr_fuzz_san})
  # lasr_lib is defined later in CMakeLists.txt; target names resolve at generate time.
  add_executable(fuzz_scenario ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/fuzz_scenario.c)
  target_link_libraries(fuzz_scenario PRIVATE lasr_lib)
  target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_scenario PRIVATE -Wall -Wextra)
  set_target_properties(fuzz_scenario PROPERTIES LINKER_LANGUAGE CXX)
endif()
