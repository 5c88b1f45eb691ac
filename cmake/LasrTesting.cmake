# Tests are discovered by name, so that every area adds tests without editing CMake:
#   tests/<label>/test_<name>.c   a C program linked with lasr_lib (and tests/common), run
#                                 with no arguments
#   tests/<label>/test_<name>.sh  a bash script;   tests/<label>/test_<name>.py  python3
# <label> is the folder: unit, verify, regress, e2e (whole commands end to end), fault,
# extreme, heavy.  Tests in
# tests/heavy/ are registered only with -DLASR_HEAVY_TESTS=ON (then ctest -L heavy).
# Every test gets the environment:
#   LASR_BIN         path of the lasr executable
#   LASR_SOURCE_DIR  the source tree (scenarios/, tests/data/)
#   LASR_TEST_TMP    a scratch folder of its own (tests create and empty it themselves)
# Each test prints "N passed, N failed" and exits non-zero on failure.
set(LASR_TEST_LABELS unit verify regress e2e fault extreme heavy)
# Debian's python3 carries python3-meshio; prefer it over any other interpreter on PATH.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
else()
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
endif()

# Test code shared beyond testlib.c, outside the simulator's library: the synthetic
# matrices of the linear-solver tests and benchmark (tests/common/testmat.c).
add_library(lasr_testcommon STATIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/common/testmat.c)
target_include_directories(lasr_testcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/common)
target_link_libraries(lasr_testcommon PUBLIC lasr_lib)
target_compile_options(lasr_testcommon PRIVATE ${LASR_WARNINGS})

option(LASR_HEAVY_TESTS "Register the long [heavy] validation tests" OFF)
foreach(label ${LASR_TEST_LABELS})
  if(label STREQUAL "heavy" AND NOT LASR_HEAVY_TESTS)
    continue()
  endif()
  file(GLOB _c_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${label}/test_*.c)
  file(GLOB _sh_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${label}/test_*.sh)
  file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${label}/test_*.py)
  foreach(src ${_c_tests} ${_sh_tests} ${_py_tests})
    get_filename_component(_name ${src} NAME_WE)
    get_filename_component(_ext ${src} EXT)
    set(_test ${label}.${_name})
    set(_tmp ${CMAKE_CURRENT_BINARY_DIR}/test-tmp/${_test})
    if(_ext STREQUAL ".c")
      add_executable(${label}_${_name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/tests/common/testlib.c)
      target_include_directories(${label}_${_name} PRIVATE
        ${CMAKE_CURRENT_SOURCE_DIR}/tests/common ${CMAKE_CURRENT_SOURCE_DIR}/src
        ${CMAKE_CURRENT_SOURCE_DIR}/models)
      # lasr_app: the subcommands and command-line tables, for the tests of the parser
      target_link_libraries(${label}_${_name} PRIVATE lasr_testcommon lasr_app lasr_lib)
      target_compile_options(${label}_${_name} PRIVATE ${LASR_WARNINGS})
      set_target_properties(${label}_${_name} PROPERTIES LINKER_LANGUAGE CXX
        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tests)
      set(_cmd $<TARGET_FILE:${label}_${_name}>)
    elseif(_ext STREQUAL ".sh")
      set(_cmd bash ${src})
    else()
      set(_cmd ${Python3_EXECUTABLE} ${src})
    endif()
    add_test(NAME ${_test} COMMAND ${CMAKE_COMMAND} -E env
      LASR_BIN=$<TARGET_FILE:lasr>
      LASR_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
      LASR_TEST_TMP=${_tmp}
      ${LASR_SANITIZER_ENV}
      ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR} ${_cmd})
    set_tests_properties(${_test} PROPERTIES LABELS ${label} TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
endforeach()
