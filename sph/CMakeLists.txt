# wecsph::sph — the weakly-compressible SPH solver, scene input, bodies, waves, probes, output.
# Also holds what the ROM shares with it (device geometry, wave theory, input dictionary),
# because data flows sph -> calibration -> rom and never back.
file(GLOB_RECURSE WECSPH_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wecsph_sph STATIC ${WECSPH_SPH_SOURCES})
add_library(wecsph::sph ALIAS wecsph_sph)
target_include_directories(wecsph_sph PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(wecsph_sph SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(wecsph_sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus
                                        fmt::fmt spdlog::spdlog ${HDF5_C_LIBRARIES}
                                 PRIVATE wecsph_warnings)
target_compile_definitions(wecsph_sph PUBLIC WECSPH_VERSION="${PROJECT_VERSION}"
                                             WECSPH_GIT_COMMIT="${WECSPH_GIT_COMMIT}")
