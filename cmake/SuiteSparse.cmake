# Debian's SuiteSparse 5.12 ships no CMake package; find the headers and libraries directly.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(component cholmod umfpack spqr amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${component}_LIBRARY ${component} REQUIRED)
  if(NOT TARGET SuiteSparse::${component})
    add_library(SuiteSparse::${component} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${component} PROPERTIES
      IMPORTED_LOCATION ${SUITESPARSE_${component}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${SUITESPARSE_INCLUDE_DIR})
  endif()
endforeach()
