# A consumer outside the tree: find_package(ihi) must give ihi::ihi.
cmake_minimum_required(VERSION 3.20)
project(ihi_consumer C)
find_package(ihi REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE ihi::ihi)
