viabot_add_layer(models
  SOURCES
    arc_model.cpp
    unicycle.cpp
    car_like.cpp
  DEPENDS geometry)
