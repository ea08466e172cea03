# wecsph::rom — reduced-order pitch model (hydrostatics, excitation, radiation, PTO), CVODE, NLopt.
file(GLOB_RECURSE WECSPH_ROM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# It depends on wecsph::common only, never on the SPH solver (Repository.LibrariesIncludeOnlyBelowThem).
set(WECSPH_ROM_DEPS wecsph::common OpenMP::OpenMP_CXX NLopt::nlopt SUNDIALS::cvode_shared
                    SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
                    SUNDIALS::sunlinsoldense_shared)
if(WECSPH_ROM_SOURCES)
  add_library(wecsph_rom STATIC ${WECSPH_ROM_SOURCES})
  target_link_libraries(wecsph_rom PUBLIC ${WECSPH_ROM_DEPS} PRIVATE wecsph_warnings)
else()  # until the first source lands
  add_library(wecsph_rom INTERFACE)
  target_link_libraries(wecsph_rom INTERFACE ${WECSPH_ROM_DEPS})
endif()
add_library(wecsph::rom ALIAS wecsph_rom)
