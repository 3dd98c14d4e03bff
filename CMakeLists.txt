cmake_minimum_required(VERSION 3.22)
project(paa_suite VERSION 0.1.0 LANGUAGES C CXX)

# PAA Suite: pneumatic adaptive absorber simulation, optimisation, studies and diagnosis.
# Every dependency comes from Debian's packages (scripts/install-deps.sh); nothing is
# downloaded at build time.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PAA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PAA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(PAA_BENCH "Build the Google Benchmark targets" ON)
option(PAA_MPI "Build the MPI study runner (OpenMPI)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(PAA_FUZZ)
  # Every library instrumented for libFuzzer's coverage and checked by ASan and UBSan; only the
  # fuzz targets (fuzz/) link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PAA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(NLopt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
if(PAA_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

include_directories(${PROJECT_SOURCE_DIR})

# The Python module `paa` (app/python/, README "Python"): pybind11 and numpy from Debian's
# packages. Debian's interpreter (/usr/bin/python3, which has python3-numpy) is the default even
# when another python3 comes first on PATH (pyenv's has no numpy); -DPython_EXECUTABLE=...
# chooses another. PAA_PYTHON is ON by default when pybind11, the Python headers and numpy are
# found, and then the libraries are compiled as position-independent code (they are linked into
# the shared module); -fno-semantic-interposition keeps the inlining of a non-PIC build.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the paa module")
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(PAA_PYTHON_FOUND OFF)
if(Python_Interpreter_FOUND AND Python_Development.Module_FOUND AND Python_NumPy_FOUND
   AND pybind11_FOUND)
  set(PAA_PYTHON_FOUND ON)
endif()
# A sanitizer build with GCC runs the Python tests with GCC's ASan runtime preloaded into the
# uninstrumented interpreter (tests/python/CMakeLists.txt); with another compiler, and in a
# fuzzer build, the module is not built by default.
set(_paa_python_default ${PAA_PYTHON_FOUND})
if(PAA_FUZZ OR (PAA_SANITIZE AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU"))
  set(_paa_python_default OFF)
endif()
option(PAA_PYTHON "Build the paa Python module (pybind11, numpy)" ${_paa_python_default})
if(PAA_PYTHON)
  if(NOT PAA_PYTHON_FOUND)
    message(FATAL_ERROR "PAA_PYTHON=ON needs pybind11-dev, python3-dev and python3-numpy "
                        "(scripts/install-deps.sh); Python_EXECUTABLE = ${Python_EXECUTABLE}")
  endif()
  message(STATUS "paa Python module: ${Python_EXECUTABLE} (Python ${Python_VERSION}, numpy "
                 "${Python_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

add_subdirectory(core)
add_subdirectory(optim)
add_subdirectory(studies)
add_subdirectory(app)
if(PAA_PYTHON)
  add_subdirectory(app/python)
endif()

enable_testing()
find_package(GTest REQUIRED)
add_subdirectory(tests)
if(PAA_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(PAA_FUZZ)
  add_subdirectory(fuzz)
endif()
