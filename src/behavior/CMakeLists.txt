viabot_add_layer(behavior
  SOURCES
    velocity_profile.cpp
    behavior.cpp
    behavior_automaton.cpp
    planar_rows.cpp
  DEPENDS geometry models)
