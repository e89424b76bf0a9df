cmake_minimum_required(VERSION 3.25)
project(fretwear VERSION 0.1.0 LANGUAGES C
        DESCRIPTION "Fretting wear of a partial-slip contact, cycle by cycle and as N -> infinity")

include(GNUInstallDirs)
include(CTest)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -pedantic)
endif()

# OpenBLAS is Debian's fast LAPACK provider; FindLAPACK picks what BLA_VENDOR names.
if(NOT DEFINED BLA_VENDOR)
  set(BLA_VENDOR OpenBLAS)
endif()
find_package(LAPACK REQUIRED)
find_package(GSL REQUIRED)
find_package(PkgConfig REQUIRED)

configure_file(include/fretwear_version.h.in
               ${PROJECT_BINARY_DIR}/include/fretwear_version.h @ONLY)

add_subdirectory(src)

# The Fortran module is built when a Fortran compiler exists; the C library
# and everything else build without one.
option(FRETWEAR_FORTRAN "Build the Fortran 2003 module if a compiler is found" ON)
if(FRETWEAR_FORTRAN)
  include(CheckLanguage)
  check_language(Fortran)
  if(CMAKE_Fortran_COMPILER)
    enable_language(Fortran)
    add_subdirectory(fortran)
  else()
    message(STATUS "fretwear: no Fortran compiler, the Fortran module is skipped")
  endif()
endif()
add_subdirectory(apps/fretwear)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
