# Find every library lasr uses (toolchain.md).  SuiteSparse 5.12 ships neither CMake
# config nor pkg-config files, so KLU and CHOLMOD are found by hand here.
find_package(PkgConfig REQUIRED)

find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixsparse sunlinsolklu)

# Threaded chemistry (solver.threads): OpenMP and SUNDIALS' OpenMP N_Vector.  Optional: a
# build without them integrates serially and refuses solver.threads > 1.  Only
# src/chem/cvode_chem.c uses OpenMP, so only it is compiled with the flag; the libraries
# ride on the SUNDIALS::nvecserial target that lasr_lib already links.
find_package(OpenMP COMPONENTS C QUIET)
set(LASR_HAVE_NVECOPENMP OFF)
if(OpenMP_C_FOUND AND TARGET SUNDIALS::nvecopenmp)
  set(LASR_HAVE_NVECOPENMP ON)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/chem/cvode_chem.c PROPERTIES
    COMPILE_OPTIONS "${OpenMP_C_FLAGS}" COMPILE_DEFINITIONS LASR_HAVE_NVECOPENMP=1)
  set_property(TARGET SUNDIALS::nvecserial APPEND PROPERTY
    INTERFACE_LINK_LIBRARIES SUNDIALS::nvecopenmp ${OpenMP_C_LIBRARIES})
else()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/chem/cvode_chem.c PROPERTIES
    COMPILE_OPTIONS "-Wno-unknown-pragmas")
endif()

# --- SuiteSparse: KLU and CHOLMOD ------------------------------------------------
find_package(KLU CONFIG QUIET)      # SuiteSparse >= 7 provides config files
find_package(CHOLMOD CONFIG QUIET)
if(NOT TARGET SuiteSparse::KLU OR NOT TARGET SuiteSparse::CHOLMOD)
  find_path(LASR_SUITESPARSE_INCLUDE klu.h PATH_SUFFIXES suitesparse REQUIRED)
  foreach(lib klu amd colamd btf cholmod camd ccolamd suitesparseconfig)
    find_library(LASR_SS_${lib} NAMES ${lib} REQUIRED)
  endforeach()
  find_library(LASR_METIS_LIB NAMES metis)
  if(NOT TARGET SuiteSparse::KLU)
    add_library(SuiteSparse::KLU INTERFACE IMPORTED)
    set_target_properties(SuiteSparse::KLU PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES ${LASR_SUITESPARSE_INCLUDE}
      INTERFACE_LINK_LIBRARIES "${LASR_SS_klu};${LASR_SS_btf};${LASR_SS_amd};${LASR_SS_colamd};${LASR_SS_suitesparseconfig}")
  endif()
  if(NOT TARGET SuiteSparse::CHOLMOD)
    add_library(SuiteSparse::CHOLMOD INTERFACE IMPORTED)
    set(_cholmod_libs "${LASR_SS_cholmod};${LASR_SS_amd};${LASR_SS_camd};${LASR_SS_colamd};${LASR_SS_ccolamd};${LASR_SS_suitesparseconfig}")
    if(LASR_METIS_LIB)
      list(APPEND _cholmod_libs ${LASR_METIS_LIB})
    endif()
    set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES ${LASR_SUITESPARSE_INCLUDE}
      INTERFACE_LINK_LIBRARIES "${_cholmod_libs}")
  endif()
endif()

find_package(CGAL 5.4 REQUIRED)
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT TARGET hdf5::hdf5)
  add_library(hdf5::hdf5 INTERFACE IMPORTED)
  set_target_properties(hdf5::hdf5 PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${HDF5_C_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${HDF5_C_LIBRARIES}")
endif()
find_package(GSL 2.6 REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

# MPI is optional: sweeps across machines use it when present.
find_package(MPI COMPONENTS C QUIET)
set(LASR_HAVE_MPI ${MPI_C_FOUND})
