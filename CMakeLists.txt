cmake_minimum_required(VERSION 3.25)
project(wecsph VERSION 0.1.0 LANGUAGES CXX C)

# wecsph: SPH solver (sph) -> calibration -> reduced-order pitch model (rom) -> optimisation (tools);
# sph and rom each depend only on common (device geometry, wave theory, the checked TOML reader).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WECSPH_WERROR "Treat warnings in our code as errors" ON)
option(WECSPH_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(WECSPH_TESTS "Build the test suite" ON)

# Dependencies: Debian packages only, nothing downloaded or vendored.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)  # std::thread (calibration runs SPH jobs side by side)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(NLopt REQUIRED)
find_package(SUNDIALS REQUIRED)
if(WECSPH_TESTS)
  find_package(GTest REQUIRED)
endif()

# Version and commit, baked into the binary for `wec --version` and run.h5 provenance.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE WECSPH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT WECSPH_GIT_COMMIT)
  set(WECSPH_GIT_COMMIT "unknown")  # for the configure message only; sph/ regenerates it per build
endif()

# Warning flags for our own targets only (dependencies' headers are SYSTEM includes).
add_library(wecsph_warnings INTERFACE)
target_compile_options(wecsph_warnings INTERFACE -Wall -Wextra $<$<BOOL:${WECSPH_WERROR}>:-Werror>
                                                 $<$<BOOL:${WECSPH_NATIVE}>:-march=native>)

add_subdirectory(common)
add_subdirectory(sph)
add_subdirectory(rom)
add_subdirectory(calibration)
add_subdirectory(tools)
if(WECSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

message(STATUS "wecsph ${PROJECT_VERSION} (${WECSPH_GIT_COMMIT}): Eigen ${Eigen3_VERSION}, HDF5 ${HDF5_VERSION}, "
               "NLopt ${NLopt_VERSION}, SUNDIALS ${SUNDIALS_VERSION}, OpenMP ${OpenMP_CXX_VERSION}, "
               "toml++ ${tomlplusplus_VERSION}, CLI11 ${CLI11_VERSION}, fmt ${fmt_VERSION}, spdlog ${spdlog_VERSION}")
