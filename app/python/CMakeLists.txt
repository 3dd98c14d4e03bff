# The Python module `paa` (issue 13): a pybind11 extension over the suite's libraries, written
# to <build>/python/paa.<abi>.so, so that `sys.path.insert(0, "build/python"); import paa` works
# from the repository root (README "Python"). Every call into the suite's jobs is in jobs.cpp
# (the adapter); the other files are the Python side (module, conversions, errors, the runner
# that releases the GIL, relays progress and honours KeyboardInterrupt).
pybind11_add_module(paa_python
  module.cpp jobs.cpp runner.cpp convert.cpp toml_text.cpp errors.cpp)
set_target_properties(paa_python PROPERTIES OUTPUT_NAME paa
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(paa_python PRIVATE paa_app paa_studies paa_optim paa_core Python::NumPy
                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
target_compile_definitions(paa_python PRIVATE PAA_VERSION="${PROJECT_VERSION}")
