add_executable(lp lp.c cmd_reduced.c cmd_multibody.c cli_common.c)
target_link_libraries(lp PRIVATE lp_reduced lp_multibody lp_core)
