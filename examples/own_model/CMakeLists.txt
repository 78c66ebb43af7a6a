# A model of its own on the generic engine of an installed hevdp.
cmake_minimum_required(VERSION 3.21)
project(hevdp_own_model LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hevdp 0.1 CONFIG REQUIRED)
# The shared header's text goes into the program for the OpenCL build:
# defines const char* hevdp_embedded_tank_model_h().
hevdp_embed_sources(${CMAKE_CURRENT_BINARY_DIR}/embedded_tank_model.cpp ${CMAKE_CURRENT_SOURCE_DIR}/tank_model.h)
add_executable(own_model own_model.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_tank_model.cpp)
target_include_directories(own_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(own_model PRIVATE hevdp::engine)
