set(FW_SOURCES
  # base
  errors.c version.c roots.c
  # profile: closed forms (7.1), general profiles, the backend table
  profile.c stick.c asymptotic.c monotone_cubic.c profile_table.c profile_general.c
  stick_general.c asymptotic_general.c profile_backend.c
  # parameters
  params.c
  # discretisation: mesh, kernel, fields, the stage of a step
  mesh.c kernel.c kernel_near.c fields.c slip.c wear.c contact.c contact_da.c newton_matrix.c stage.c
  stress.c
  # integrator: schemes, step control, error estimate, steady state, driver
  scheme.c control.c step_error.c steady.c integ.c driver.c
  # case: creation, stepping, results, error estimates
  case_create.c case_step.c case_results.c estimate.c mesh_tol.c
  # fatigue: tractions over the load cycle, stresses below the surface,
  # critical-plane parameters, and their case glue
  cycle.c subsurface.c critical_plane.c cycle_case.c)

# One set of objects gives the installed shared library (only fw_ symbols
# visible) and a static archive the unit tests link to reach internal modules.
add_library(fretwear_objects OBJECT ${FW_SOURCES})
set_target_properties(fretwear_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_compile_definitions(fretwear_objects PRIVATE FW_BUILDING_LIBRARY)
# Debug information in every build type: it does not change the code, and
# the ABI check (abidiff against abi/libfretwear.abi) reads the types from it.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(fretwear_objects PRIVATE -g)
endif()
target_include_directories(fretwear_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
target_link_libraries(fretwear_objects PUBLIC GSL::gsl LAPACK::LAPACK m)

add_library(fretwear SHARED $<TARGET_OBJECTS:fretwear_objects>)
add_library(fretwear::fretwear ALIAS fretwear)
set_target_properties(fretwear PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(fretwear PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fretwear PRIVATE GSL::gsl LAPACK::LAPACK m)

add_library(fretwear_internal STATIC $<TARGET_OBJECTS:fretwear_objects>)
target_include_directories(fretwear_internal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fretwear_internal PUBLIC fretwear_objects)

install(TARGETS fretwear EXPORT fretwearTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/fretwear.h
              ${PROJECT_BINARY_DIR}/include/fretwear_version.h
              ${PROJECT_SOURCE_DIR}/bindings/cpp/fretwear.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
