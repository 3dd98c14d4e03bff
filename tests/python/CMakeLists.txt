# The pytest suite of the Python module (tests/python/test_*.py) and the example study
# (examples/python_study.py), run by CTest with the module from this build tree.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE _paa_no_pytest OUTPUT_QUIET ERROR_QUIET)
set(_paa_python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "PAA_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PAA_BINARY_DIR=${PROJECT_BINARY_DIR}"
    "PYTHONDONTWRITEBYTECODE=1" "MPLBACKEND=Agg")
if(PAA_SANITIZE)
  # An instrumented module in an uninstrumented interpreter: ASan's runtime must be loaded first,
  # with libstdc++ right after it (else ASan's __cxa_throw interceptor finds no real __cxa_throw
  # and aborts at the first C++ exception); the interpreter's own allocations live until exit,
  # so leak checking is off for these two tests (the C++ tests keep it).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _paa_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE _paa_stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _paa_python_env "LD_PRELOAD=${_paa_asan} ${_paa_stdcxx}" "ASAN_OPTIONS=detect_leaks=0")
endif()
if(_paa_no_pytest)
  message(WARNING "pytest not found for ${Python_EXECUTABLE} (python3-pytest): the Python "
                  "tests are not run")
else()
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${_paa_python_env}" TIMEOUT 600)
endif()
add_test(NAME python_example
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python_study.py
                 --out ${PROJECT_BINARY_DIR}/python_example
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(python_example PROPERTIES ENVIRONMENT "${_paa_python_env}" TIMEOUT 300)
