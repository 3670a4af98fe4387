viabot_add_test(test_tasks SOURCES test_tasks.cpp LAYERS geometry models behavior sim)
