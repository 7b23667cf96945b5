add_library(lp_multibody STATIC multibody_model.c)
target_include_directories(lp_multibody PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lp_multibody PUBLIC lp_core PkgConfig::ODE m)
