add_executable(lp lp.c cmd_reduced.c cli_common.c)
target_link_libraries(lp PRIVATE lp_reduced lp_core)
