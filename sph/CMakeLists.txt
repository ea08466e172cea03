# wecsph::sph — the weakly-compressible SPH solver, scene input, bodies, waves, probes, output.
# What the ROM shares with it (device geometry, wave theory, the input dictionary) is in
# common/ (wecsph::common), the only wecsph library it depends on.
file(GLOB_RECURSE WECSPH_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# version.cpp is regenerated at every build (not only at configure), so `wec --version` and the
# provenance in run.h5 name the commit that was actually built.
set(WECSPH_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(wecsph_version_cpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/version.cpp.in -DOUTPUT=${WECSPH_VERSION_CPP}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${WECSPH_VERSION_CPP}
  COMMENT "wecsph version and git commit")
add_library(wecsph_sph STATIC ${WECSPH_SPH_SOURCES} ${WECSPH_VERSION_CPP})
add_dependencies(wecsph_sph wecsph_version_cpp)
add_library(wecsph::sph ALIAS wecsph_sph)
target_include_directories(wecsph_sph PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(wecsph_sph SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(wecsph_sph PUBLIC wecsph::common Eigen3::Eigen OpenMP::OpenMP_CXX
                                        tomlplusplus::tomlplusplus
                                        fmt::fmt spdlog::spdlog ${HDF5_C_LIBRARIES}
                                 PRIVATE wecsph_warnings)
# The pair loop's vectorised pass takes square roots and computes terms it may then discard (a
# pair in the skin, a receding pair's viscosity): with errno semantics GCC keeps a scalar call per
# root, and with trapping math it will not compute a discarded term unconditionally, so either
# keeps the loop scalar. Neither option changes a result (no reassociation, no fast math).
# On x86-64 the same code is also built for AVX2 (no FMA, so it rounds as the baseline does) and
# chosen at run time when the CPU has it (sph/core/pair_block.hpp).
set(WECSPH_PAIR_FLAGS -fno-math-errno -fno-trapping-math)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/pair_block.cpp PROPERTIES
                            COMPILE_OPTIONS "${WECSPH_PAIR_FLAGS}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_compile_definitions(wecsph_sph PRIVATE WECSPH_PAIR_LOOP_AVX2)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/pair_block_avx2.cpp PROPERTIES
                              COMPILE_OPTIONS "${WECSPH_PAIR_FLAGS};-mavx2;-mno-fma")
endif()
