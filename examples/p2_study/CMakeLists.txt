# The paper's four strategies from C++ against an installed hevdp.
cmake_minimum_required(VERSION 3.21)
project(hevdp_p2_study LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hevdp 0.1 CONFIG REQUIRED)
add_executable(p2_study p2_study.cpp)
target_link_libraries(p2_study PRIVATE hevdp::p2)
