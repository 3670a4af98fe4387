viabot_add_test(models_arc_motion_test SOURCES arc_motion_test.cpp LAYERS geometry models)
viabot_add_test(models_arc_model_test SOURCES arc_model_test.cpp LAYERS geometry models)
viabot_add_test(models_unicycle_test SOURCES unicycle_test.cpp LAYERS geometry models)
viabot_add_test(models_car_like_test SOURCES car_like_test.cpp LAYERS geometry models)
