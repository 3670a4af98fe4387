# Test support shared by the layers' tests.
#
# viabot_counting_allocator: link it into a test to count allocations per
# thread (see counting_allocator.hpp):
#   viabot_add_test(step_alloc_test SOURCES step_alloc_test.cpp LAYERS behavior)
#   target_link_libraries(step_alloc_test PRIVATE viabot_counting_allocator)
add_library(viabot_counting_allocator OBJECT counting_allocator.cpp)
target_include_directories(viabot_counting_allocator PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(viabot_counting_allocator PUBLIC viabot_flags)

viabot_add_test(counting_allocator_test SOURCES counting_allocator_test.cpp)
target_include_directories(counting_allocator_test PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(counting_allocator_test PRIVATE viabot_counting_allocator Eigen3::Eigen)
