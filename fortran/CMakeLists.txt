# The Fortran 2003 modules: fretwear_c (raw bind(C) layer) and fretwear
# (derived types with type-bound procedures). Built only when a Fortran
# compiler was found (top-level CMakeLists.txt).
add_library(fretwear_fortran SHARED fretwear_c.f90 fretwear.f90)
add_library(fretwear::fretwear_fortran ALIAS fretwear_fortran)
set(FW_FORTRAN_MODDIR ${PROJECT_BINARY_DIR}/fortran/mod)
set_target_properties(fretwear_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY ${FW_FORTRAN_MODDIR}
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  INSTALL_RPATH "$ORIGIN") # finds libfretwear beside it once installed
# .mod files are compiler-specific: installed under a directory named for it
set(FW_FORTRAN_MODDIR_INSTALL
  ${CMAKE_INSTALL_INCLUDEDIR}/fretwear/${CMAKE_Fortran_COMPILER_ID}-${CMAKE_Fortran_COMPILER_VERSION}
  PARENT_SCOPE)
set(moddir_install
  ${CMAKE_INSTALL_INCLUDEDIR}/fretwear/${CMAKE_Fortran_COMPILER_ID}-${CMAKE_Fortran_COMPILER_VERSION})
target_include_directories(fretwear_fortran PUBLIC
  $<BUILD_INTERFACE:${FW_FORTRAN_MODDIR}>
  $<INSTALL_INTERFACE:${moddir_install}>)
target_link_libraries(fretwear_fortran PUBLIC fretwear)
if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU")
  target_compile_options(fretwear_fortran PRIVATE -std=f2008 -Wall -Wextra)
endif()

install(TARGETS fretwear_fortran EXPORT fretwearTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${FW_FORTRAN_MODDIR}/ DESTINATION ${moddir_install})

add_subdirectory(${PROJECT_SOURCE_DIR}/examples/fortran ${PROJECT_BINARY_DIR}/examples/fortran)
