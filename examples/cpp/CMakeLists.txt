# A consumer of cinecam, three ways (docs/BINDINGS.md, "C and C++"):
#   cmake -S examples/cpp -B build -DCMAKE_PREFIX_PATH=PREFIX        the SDK `cmake --install` wrote
#   cmake -S examples/cpp -B build -DCINECAM_FROM=subdirectory        add_subdirectory of this repository
#   cmake -S examples/cpp -B build -DCINECAM_FROM=fetch               FetchContent (clones CINECAM_GIT_REPOSITORY)
# The last two build the library with cargo.
cmake_minimum_required(VERSION 3.16)
project(cinecam_shoot CXX)

set(CINECAM_FROM package CACHE STRING "where cinecam comes from: package, subdirectory or fetch")
if(CINECAM_FROM STREQUAL "package")
  find_package(cinecam 0.1 REQUIRED)
elseif(CINECAM_FROM STREQUAL "subdirectory")
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../.." cinecam)
elseif(CINECAM_FROM STREQUAL "fetch")
  # Defaults to this checkout, so it works offline; point it at your mirror and tag.
  set(CINECAM_GIT_REPOSITORY "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE STRING "git URL of cinecam")
  set(CINECAM_GIT_TAG HEAD CACHE STRING "git tag, branch or commit of cinecam")
  include(FetchContent)
  FetchContent_Declare(cinecam GIT_REPOSITORY "${CINECAM_GIT_REPOSITORY}" GIT_TAG "${CINECAM_GIT_TAG}")
  FetchContent_MakeAvailable(cinecam)
else()
  message(FATAL_ERROR "CINECAM_FROM=${CINECAM_FROM}: use package, subdirectory or fetch")
endif()

add_executable(shoot shoot.cpp)
target_link_libraries(shoot PRIVATE cinecam::cpp)
target_compile_options(shoot PRIVATE -Wall -Wextra -Werror)
