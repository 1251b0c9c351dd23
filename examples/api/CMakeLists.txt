# A program of a user's own on the public API, built and run by the tests so that it stays true.
add_executable(grow grow.cpp)
target_link_libraries(grow PRIVATE anygeo_api)
