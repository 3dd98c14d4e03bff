# paa_optim: problems built on paa_core (design optimisation, Ipopt bound, least squares,
# diagnosis). Depends on core, never the reverse.
file(GLOB PAA_OPTIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(PAA_OPTIM_SOURCES)
  add_library(paa_optim STATIC ${PAA_OPTIM_SOURCES})
else()
  add_library(paa_optim INTERFACE)
endif()
target_link_libraries(paa_optim PUBLIC paa_core NLopt::nlopt PkgConfig::IPOPT nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
