# LasrSanitizers.cmake — option LASR_SANITIZE: build every target (C and C++, the CGAL
# shim included) with AddressSanitizer and UndefinedBehaviorSanitizer.
#
# -fno-sanitize-recover=undefined makes the first undefined behaviour abort the program,
# so that a test cannot pass while UBSan prints a report.  -fno-omit-frame-pointer gives
# readable stacks.  The tests get ASAN_OPTIONS/UBSAN_OPTIONS/LSAN_OPTIONS from
# LasrTesting.cmake (LASR_SANITIZER_ENV) when this option is on; the leak suppressions
# (tests/fuzz/lsan.supp) name third-party libraries only.
option(LASR_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

set(LASR_SANITIZER_ENV "")
if(LASR_SANITIZE)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "LASR_SANITIZE needs GCC or Clang (compiler: ${CMAKE_C_COMPILER_ID})")
  endif()
  set(_lasr_san_flags -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_compile_options(${_lasr_san_flags})
  add_link_options(${_lasr_san_flags})
  # fast_unwind_on_malloc=0: the frame-pointer unwinder stops at the first frame of a
  # library built without frame pointers (OpenMPI), so its leaks could not be matched
  # by the suppressions; the DWARF unwinder costs ~15 % here.  disable_dlclose keeps
  # OpenMPI's plugins mapped so that their frames keep their names.
  set(LASR_SANITIZER_ENV
    "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/lsan.supp:print_suppressions=0"
    "OMPI_MCA_mca_base_component_disable_dlclose=1")
endif()
