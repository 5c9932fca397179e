# A project outside chatter's tree that finds the installed library.
cmake_minimum_required(VERSION 3.25)
project(chatter_consumer LANGUAGES CXX)
find_package(chatter REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE chatter::chatter)
