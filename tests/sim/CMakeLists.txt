viabot_add_test(test_tasks SOURCES test_tasks.cpp LAYERS geometry models behavior sim)
viabot_add_test(test_neighbor_grid SOURCES test_neighbor_grid.cpp LAYERS geometry models behavior sim)
viabot_add_test(test_avoid_robots SOURCES test_avoid_robots.cpp LAYERS geometry models behavior sim)
viabot_add_test(test_simulation SOURCES test_simulation.cpp LAYERS geometry models behavior sim)
