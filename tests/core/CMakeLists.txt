# core/ is header-only: the tests see its headers directly.
viabot_add_test(core_heading_trig_test SOURCES heading_trig_test.cpp)
find_package(Threads REQUIRED)
target_include_directories(core_heading_trig_test PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(core_heading_trig_test PRIVATE Threads::Threads)
# numeric.hpp needs Eigen, which the geometry layer brings.
viabot_add_test(core_wrap_angle_test SOURCES wrap_angle_test.cpp LAYERS geometry)
viabot_add_test(core_format_test SOURCES format_test.cpp)
target_include_directories(core_format_test PRIVATE ${PROJECT_SOURCE_DIR}/include)
