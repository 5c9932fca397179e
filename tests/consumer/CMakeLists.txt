# A project outside chatter's tree that finds the installed library and its component hdf5.
cmake_minimum_required(VERSION 3.25)
project(chatter_consumer LANGUAGES CXX)
find_package(chatter REQUIRED COMPONENTS hdf5)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE chatter::chatter)
add_executable(consumer_hdf5 hdf5_main.cpp)
target_link_libraries(consumer_hdf5 PRIVATE chatter::hdf5)
