viabot_add_test(test_tasks SOURCES test_tasks.cpp LAYERS geometry models behavior sim)
viabot_add_test(test_neighbor_grid SOURCES test_neighbor_grid.cpp LAYERS geometry models behavior sim)
viabot_add_test(test_avoid_robots SOURCES test_avoid_robots.cpp LAYERS geometry models behavior sim)
viabot_add_test(test_simulation SOURCES test_simulation.cpp LAYERS geometry models behavior sim)
# The pool is internal to the sim layer: its header is in src/.
viabot_add_test(test_worker_pool SOURCES test_worker_pool.cpp LAYERS geometry models behavior sim)
target_include_directories(test_worker_pool PRIVATE ${PROJECT_SOURCE_DIR}/src)
viabot_add_test(test_name_index SOURCES test_name_index.cpp LAYERS geometry models behavior sim)
target_include_directories(test_name_index PRIVATE ${PROJECT_SOURCE_DIR}/src)
