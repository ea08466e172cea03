# One test executable per library folder; tests/<lib>/ mirrors <lib>/.
include(GoogleTest)
# Published reference tables the tests compare against live in data/validation/ (each file names
# its source in its header); nothing outside the repository is read.
function(wecsph_add_test_dir dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${dir} ${srcs})
  target_link_libraries(test_${dir} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main wecsph_warnings)
  target_compile_definitions(test_${dir} PRIVATE WECSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 WECSPH_WEC_EXE="$<TARGET_FILE:wec>")
  add_dependencies(test_${dir} wec)
  set(timeout 1500)
  if(dir STREQUAL "validation")
    set(timeout 3600)  # fine-resolution runs: 20-60 min single-threaded on the shared machine
  endif()
  gtest_discover_tests(test_${dir} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir} TIMEOUT ${timeout}
                       WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endfunction()
wecsph_add_test_dir(common wecsph::common)
wecsph_add_test_dir(sph wecsph::sph)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_test(NAME PairLoop.Avx2CodeStaysInItsFile
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sph/core/check_avx2_object.sh ${CMAKE_NM}
                   "$<TARGET_OBJECTS:wecsph_sph>"
           COMMAND_EXPAND_LISTS)
  set_tests_properties(PairLoop.Avx2CodeStaysInItsFile PROPERTIES LABELS sph)
endif()
# A clone needs nothing beside the repository: no file names a path outside it (the full check,
# a fresh clone built and tested, is `bash tools/check_standalone.sh`, run by hand: a second
# build would double CI's time).
add_test(NAME Repository.NoFileNamesAPathBesideIt
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_standalone.sh --references
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(Repository.NoFileNamesAPathBesideIt PROPERTIES LABELS repository)
# Each library includes only from those below it (common <- sph, rom <- calibration <- tools):
# the ROM builds without the SPH solver; the second test proves the check refuses violations.
add_test(NAME Repository.LibrariesIncludeOnlyBelowThem
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_layers.sh WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME Repository.LayerCheckRefusesEachViolation
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_layers.sh --self-test)
set_tests_properties(Repository.LibrariesIncludeOnlyBelowThem Repository.LayerCheckRefusesEachViolation
                     PROPERTIES LABELS repository)
wecsph_add_test_dir(rom wecsph::rom)
wecsph_add_test_dir(calibration wecsph::calibration)
# Long validation runs (convergence, fine resolutions): ctest -L validation.
wecsph_add_test_dir(validation wecsph::calibration)
# after every gtest_discover_tests above, so that ctest includes it after the discovered tests
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/long_tests.cmake)
