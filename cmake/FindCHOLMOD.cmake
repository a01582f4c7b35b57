# FindCHOLMOD
# -----------
# Finds CHOLMOD from SuiteSparse (Debian's libsuitesparse-dev ships no CMake
# config). Defines the imported target CHOLMOD::CHOLMOD and the variables
# CHOLMOD_FOUND, CHOLMOD_INCLUDE_DIR, CHOLMOD_LIBRARY, CHOLMOD_VERSION.
#
# CHOLMOD needs AMD, COLAMD, CAMD, CCOLAMD and SuiteSparse_config at link
# time when linked statically; the shared library records them itself, but
# we list them so that static builds also work.

find_path(CHOLMOD_INCLUDE_DIR cholmod.h
  PATH_SUFFIXES suitesparse
  HINTS ${CHOLMOD_ROOT}/include)
find_library(CHOLMOD_LIBRARY cholmod HINTS ${CHOLMOD_ROOT}/lib)

set(_cholmod_deps amd colamd camd ccolamd suitesparseconfig)
set(CHOLMOD_DEPENDENCY_LIBRARIES)
foreach(_dep IN LISTS _cholmod_deps)
  find_library(CHOLMOD_${_dep}_LIBRARY ${_dep} HINTS ${CHOLMOD_ROOT}/lib)
  mark_as_advanced(CHOLMOD_${_dep}_LIBRARY)
  if(CHOLMOD_${_dep}_LIBRARY)
    list(APPEND CHOLMOD_DEPENDENCY_LIBRARIES ${CHOLMOD_${_dep}_LIBRARY})
  endif()
endforeach()

if(CHOLMOD_INCLUDE_DIR AND EXISTS "${CHOLMOD_INCLUDE_DIR}/cholmod_core.h")
  file(STRINGS "${CHOLMOD_INCLUDE_DIR}/cholmod_core.h" _cholmod_version_lines
       REGEX "#define CHOLMOD_(MAIN|SUB)_VERSION[ \t]+[0-9]+")
  string(REGEX REPLACE ".*CHOLMOD_MAIN_VERSION[ \t]+([0-9]+).*" "\\1"
         _cholmod_major "${_cholmod_version_lines}")
  string(REGEX REPLACE ".*CHOLMOD_SUB_VERSION[ \t]+([0-9]+).*" "\\1"
         _cholmod_minor "${_cholmod_version_lines}")
  set(CHOLMOD_VERSION "${_cholmod_major}.${_cholmod_minor}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD
  REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR
  VERSION_VAR CHOLMOD_VERSION)

if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  add_library(CHOLMOD::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CHOLMOD_DEPENDENCY_LIBRARIES}")
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY)
