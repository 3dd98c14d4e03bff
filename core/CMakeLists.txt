# paa_core: the physics and the integrators. Knows nothing of optimisers or studies.
file(GLOB PAA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(paa_core STATIC ${PAA_CORE_SOURCES})
target_link_libraries(paa_core PUBLIC
  SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::sunlinsoldense_shared
  tomlplusplus::tomlplusplus fmt::fmt Eigen3::Eigen)
