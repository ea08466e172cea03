# wecsph::calibration — reads SPH runs (run.h5), identifies ROM parameters, writes device files.
file(GLOB_RECURSE WECSPH_CAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(WECSPH_CAL_SOURCES)
  add_library(wecsph_calibration STATIC ${WECSPH_CAL_SOURCES})
else()
  add_library(wecsph_calibration INTERFACE)
endif()
add_library(wecsph::calibration ALIAS wecsph_calibration)
if(WECSPH_CAL_SOURCES)
  target_link_libraries(wecsph_calibration PUBLIC wecsph::sph wecsph::rom Threads::Threads
                        PRIVATE wecsph_warnings)
else()
  target_link_libraries(wecsph_calibration INTERFACE wecsph::sph wecsph::rom)
endif()
