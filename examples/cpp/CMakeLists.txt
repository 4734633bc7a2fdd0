# A consumer of the installed SDK: cmake -S examples/cpp -B build -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.16)
project(cinecam_shoot CXX)

find_package(cinecam 0.1 REQUIRED)

add_executable(shoot shoot.cpp)
target_link_libraries(shoot PRIVATE cinecam::cpp)
target_compile_options(shoot PRIVATE -Wall -Wextra -Werror)
