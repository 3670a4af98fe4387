viabot_add_layer(sim
  SOURCES
    world.cpp
    path_clearance.cpp
    obstacle_avoidance_task.cpp
    follow_task.cpp
    patrol_task.cpp
    intercept_task.cpp
    avoid_robots_task.cpp
    circle_fleet.cpp
    neighbor_grid.cpp
    worker_pool.cpp
    simulation.cpp
  DEPENDS geometry models behavior)
