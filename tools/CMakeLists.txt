# The `wec` command: one executable, CLI11 subcommands, one file per command family.
file(GLOB WECSPH_WEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wec/*.cpp)
add_executable(wec ${WECSPH_WEC_SOURCES})
target_link_libraries(wec PRIVATE wecsph::sph wecsph::rom wecsph::calibration CLI11::CLI11 wecsph_warnings)
