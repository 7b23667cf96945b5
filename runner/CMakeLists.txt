# SPDX-License-Identifier: GPL-3.0-or-later
# Running the models: one call runs either model on a scenario, and the
# sweep engine runs grids of them (in memory, or into a journaled, resumable,
# shardable file) and merges shards.
add_library(lp_runner STATIC run_model.c sweep_grid.c sweep_rows.c sweep_shard.c sweep_merge.c
                             sweep_memory.c)
target_include_directories(lp_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(lp_runner PUBLIC lp_reduced lp_multibody lp_compare lp_core Threads::Threads m)
if(LP_OPENMP)
  target_link_libraries(lp_runner PUBLIC OpenMP::OpenMP_C)
endif()
