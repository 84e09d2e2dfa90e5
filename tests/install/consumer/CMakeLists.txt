# A project outside glint's tree that knows only the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<glint's prefix>
cmake_minimum_required(VERSION 3.25)
project(glint_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(glint 0.1 CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE glint::gl glint::glint)
