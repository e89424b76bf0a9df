# The header-only C++17 wrapper (bindings/cpp), built when a C++ compiler
# exists.
add_executable(test_cpp test_cpp.cpp)
set_target_properties(test_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(test_cpp PRIVATE ${PROJECT_SOURCE_DIR}/bindings/cpp)
target_link_libraries(test_cpp PRIVATE fretwear)
add_test(NAME cpp.wrapper COMMAND test_cpp)
set_tests_properties(cpp.wrapper PROPERTIES LABELS cpp ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
