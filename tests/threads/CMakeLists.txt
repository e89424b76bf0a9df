# Thread safety (label threads): five cases in five threads at once.
find_package(Threads REQUIRED)
add_executable(test_threads test_threads.c)
target_link_libraries(test_threads PRIVATE fretwear Threads::Threads)
add_test(NAME threads.concurrent_cases COMMAND test_threads)
set_tests_properties(threads.concurrent_cases PROPERTIES LABELS threads
  ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
find_program(OBJDUMP_PROGRAM NAMES objdump)
if(OBJDUMP_PROGRAM)
  add_test(NAME threads.no_writable_globals
    COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:fretwear>
            -DOBJDUMP=${OBJDUMP_PROGRAM} -P ${CMAKE_CURRENT_SOURCE_DIR}/no_globals.cmake)
  set_tests_properties(threads.no_writable_globals PROPERTIES LABELS threads)
endif()
