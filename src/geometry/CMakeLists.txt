viabot_add_layer(geometry SOURCES
  polytope.cpp
  polytope_queries.cpp
  projection.cpp
  polygon_2d.cpp
  linear_program.cpp)
