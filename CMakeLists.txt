cmake_minimum_required(VERSION 3.25)
project(fretwear VERSION 0.3.0 LANGUAGES C
        DESCRIPTION "Fretting wear of a partial-slip contact, cycle by cycle and as N -> infinity")

include(GNUInstallDirs)
# `ctest -T memcheck -L unit` runs the unit tests under valgrind memcheck:
# any leak or invalid access fails the test.
set(MEMORYCHECK_COMMAND_OPTIONS
    "--leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect --error-exitcode=1"
    CACHE STRING "valgrind options of ctest -T memcheck")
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

# Any LAPACK FindLAPACK finds (the README installs OpenBLAS, Debian's fast
# one; -DBLA_VENDOR=... picks another).
find_package(LAPACK REQUIRED)
message(STATUS "LAPACK: ${LAPACK_LIBRARIES}")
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
add_subdirectory(apps/paper_figures)

# The installed package: find_package(fretwear) and pkg-config.
include(CMakePackageConfigHelpers)
set(FW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fretwear)
install(EXPORT fretwearTargets NAMESPACE fretwear:: DESTINATION ${FW_CMAKE_DIR})
configure_package_config_file(cmake/fretwearConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fretwearConfig.cmake INSTALL_DESTINATION ${FW_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fretwearConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fretwearConfig.cmake
              ${PROJECT_BINARY_DIR}/fretwearConfigVersion.cmake
        DESTINATION ${FW_CMAKE_DIR})
# relocatable .pc files: the prefix relative to their own directory
file(RELATIVE_PATH FW_PC_UP
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/fretwear.pc.in ${PROJECT_BINARY_DIR}/fretwear.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fretwear.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(TARGET fretwear_fortran)
  configure_file(cmake/fretwear-fortran.pc.in
                 ${PROJECT_BINARY_DIR}/fretwear-fortran.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/fretwear-fortran.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
# The example case files and the licence, next to the CLI.
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fretwear/examples)
install(FILES LICENSE README.md CHANGELOG.md CITATION.cff
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
add_subdirectory(bench)
option(FRETWEAR_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(FRETWEAR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
