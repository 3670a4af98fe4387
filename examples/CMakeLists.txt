add_executable(fig4_elliptic fig4_elliptic.cpp)
target_link_libraries(fig4_elliptic PRIVATE viabot::viabot)
add_test(NAME example.fig4_elliptic COMMAND fig4_elliptic)
