# cinecam for CMake users. Three ways in, all giving the targets cinecam::cinecam (the C ABI,
# include/cinecam.h) and cinecam::cpp (the header-only C++17 wrapper bindings/cpp/cinecam.hpp):
#   add_subdirectory(path/to/cinecam)  or  FetchContent_MakeAvailable(cinecam)  builds it with cargo;
#   cmake --install BUILD [--prefix P] installs the SDK for find_package(cinecam) and pkg-config.
# The library is built by cargo (Rust), never by CMake: CMake only drives cargo and describes
# the result. Tested on Linux (scripts/test-bindings.sh); docs/BINDINGS.md, "C and C++".
cmake_minimum_required(VERSION 3.16)

# The version comes from the generated header, so CMake cannot drift from the library.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/cinecam.h" _cinecam_defines REGEX "^#define CINECAM_(VERSION_[A-Z]+|ABI_VERSION) [0-9]+$")
foreach(_line IN LISTS _cinecam_defines)
  string(REGEX MATCH "^#define CINECAM_([A-Z_]+) ([0-9]+)$" _ "${_line}")
  set(_cinecam_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
endforeach()
project(cinecam VERSION ${_cinecam_VERSION_MAJOR}.${_cinecam_VERSION_MINOR}.${_cinecam_VERSION_PATCH} LANGUAGES C)
# Keep in step with build.rs (SONAME_MAJOR).
set(CINECAM_SONAME_MAJOR 0)

set(CINECAM_LIBRARY "" CACHE FILEPATH "A prebuilt libcinecam shared library to use instead of building one with cargo")
set(CINECAM_CARGO_PROFILE release CACHE STRING "cargo profile the library is built with (release or dev)")
set(CINECAM_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo" CACHE PATH "CARGO_TARGET_DIR for the cargo build")
option(CINECAM_SPLIT_DEBUG "Install the library stripped, its debug info in LIBDIR/.debug (needs bash and objcopy)" ON)

if(NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
  message(WARNING "cinecam: this CMake project is tested on Linux only; Windows and macOS builds are in docs/BINDINGS.md")
endif()

set(_cinecam_file "${CMAKE_SHARED_LIBRARY_PREFIX}cinecam${CMAKE_SHARED_LIBRARY_SUFFIX}")
if(CINECAM_LIBRARY)
  if(NOT EXISTS "${CINECAM_LIBRARY}")
    message(FATAL_ERROR "cinecam: CINECAM_LIBRARY=${CINECAM_LIBRARY} does not exist; build it with `cargo build --release` or leave CINECAM_LIBRARY empty to let CMake run cargo")
  endif()
  set(_cinecam_built "${CINECAM_LIBRARY}")
  add_custom_target(cinecam_cargo)
else()
  find_program(CINECAM_CARGO cargo HINTS "$ENV{CARGO_HOME}/bin" "$ENV{HOME}/.cargo/bin")
  if(NOT CINECAM_CARGO)
    message(FATAL_ERROR "cinecam: cargo not found. Install Rust (https://rustup.rs), pass -DCINECAM_CARGO=/path/to/cargo, or pass -DCINECAM_LIBRARY=/path/to/${_cinecam_file} built elsewhere")
  endif()
  if(CINECAM_CARGO_PROFILE STREQUAL "dev")
    set(_cinecam_profile_dir debug)
  else()
    set(_cinecam_profile_dir "${CINECAM_CARGO_PROFILE}")
  endif()
  set(_cinecam_built "${CINECAM_CARGO_TARGET_DIR}/${_cinecam_profile_dir}/${_cinecam_file}")
  # cargo decides what is stale, so this runs on every build and returns at once when nothing changed.
  add_custom_target(cinecam_cargo ALL
    COMMAND "${CMAKE_COMMAND}" -E env "CARGO_TARGET_DIR=${CINECAM_CARGO_TARGET_DIR}"
            "${CINECAM_CARGO}" build --locked -p cinecam --lib --profile "${CINECAM_CARGO_PROFILE}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    BYPRODUCTS "${_cinecam_built}"
    COMMENT "cargo build -p cinecam --lib --profile ${CINECAM_CARGO_PROFILE}"
    USES_TERMINAL)
endif()

# Programs linked in the build tree look for the SONAME next to the library: give them the link.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(CINECAM_SONAME "libcinecam.so.${CINECAM_SONAME_MAJOR}")
  get_filename_component(_cinecam_built_dir "${_cinecam_built}" DIRECTORY)
  add_custom_command(TARGET cinecam_cargo POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -E create_symlink "${_cinecam_file}" "${_cinecam_built_dir}/${CINECAM_SONAME}")
endif()

add_library(cinecam SHARED IMPORTED GLOBAL)
set_target_properties(cinecam PROPERTIES
  IMPORTED_LOCATION "${_cinecam_built}"
  INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/include")
if(CINECAM_SONAME)
  set_target_properties(cinecam PROPERTIES IMPORTED_SONAME "${CINECAM_SONAME}")
endif()
add_dependencies(cinecam cinecam_cargo)
add_library(cinecam::cinecam ALIAS cinecam)

add_library(cinecam_cpp INTERFACE)
target_link_libraries(cinecam_cpp INTERFACE cinecam)
target_include_directories(cinecam_cpp INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/bindings/cpp")
target_compile_features(cinecam_cpp INTERFACE cxx_std_17)
add_library(cinecam::cpp ALIAS cinecam_cpp)

# ---- cmake --install: headers, the library with its SONAME links, CMake package, pkg-config ----
include(GNUInstallDirs)
set(_cinecam_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/cinecam")
install(FILES include/cinecam.h bindings/cpp/cinecam.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
if(CINECAM_SONAME)
  # libcinecam.so.X.Y.Z, libcinecam.so.0 -> it (what programs load), libcinecam.so -> that (what -lcinecam finds).
  set(_cinecam_real "libcinecam.so.${PROJECT_VERSION}")
  set(_cinecam_links "${CMAKE_CURRENT_BINARY_DIR}/install-links")
  file(MAKE_DIRECTORY "${_cinecam_links}")
  file(CREATE_LINK "${_cinecam_real}" "${_cinecam_links}/${CINECAM_SONAME}" SYMBOLIC)
  file(CREATE_LINK "${CINECAM_SONAME}" "${_cinecam_links}/${_cinecam_file}" SYMBOLIC)
  install(FILES "${_cinecam_links}/${CINECAM_SONAME}" "${_cinecam_links}/${_cinecam_file}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  set(CINECAM_INSTALLED_LIBRARY "${_cinecam_real}")
  if(CINECAM_SPLIT_DEBUG)
    find_program(CINECAM_BASH bash)
    if(NOT CINECAM_BASH)
      message(FATAL_ERROR "cinecam: bash not found (scripts/split-debug.sh splits the debug info); install it or pass -DCINECAM_SPLIT_DEBUG=OFF")
    endif()
    # scripts/split-debug.sh on a fresh copy in the build tree after every cargo build; the
    # debuglink names the file gdb then finds in LIBDIR/.debug/ by itself.
    set(_cinecam_dist "${CMAKE_CURRENT_BINARY_DIR}/dist")
    add_custom_command(TARGET cinecam_cargo POST_BUILD
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${_cinecam_dist}"
      COMMAND "${CMAKE_COMMAND}" -E remove -f "${_cinecam_dist}/${_cinecam_real}.debug"
      COMMAND "${CMAKE_COMMAND}" -E copy "${_cinecam_built}" "${_cinecam_dist}/${_cinecam_real}"
      COMMAND "${CINECAM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/scripts/split-debug.sh" "${_cinecam_dist}/${_cinecam_real}"
      COMMENT "split debug info: ${_cinecam_dist}/${_cinecam_real}{,.debug}")
    install(PROGRAMS "${_cinecam_dist}/${_cinecam_real}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
    install(FILES "${_cinecam_dist}/${_cinecam_real}.debug" DESTINATION "${CMAKE_INSTALL_LIBDIR}/.debug")
  else()
    install(PROGRAMS "${_cinecam_built}" DESTINATION "${CMAKE_INSTALL_LIBDIR}" RENAME "${_cinecam_real}")
  endif()
else()
  install(PROGRAMS "${_cinecam_built}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  set(CINECAM_INSTALLED_LIBRARY "${_cinecam_file}")
endif()

# The package files are relocatable: they find the prefix from their own place.
file(RELATIVE_PATH CINECAM_CONFIG_TO_PREFIX "/prefix/${_cinecam_cmake_dir}" "/prefix")
file(RELATIVE_PATH CINECAM_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" CINECAM_CONFIG_TO_PREFIX "${CINECAM_CONFIG_TO_PREFIX}")
string(REGEX REPLACE "/$" "" CINECAM_PC_TO_PREFIX "${CINECAM_PC_TO_PREFIX}")
include(CMakePackageConfigHelpers)
configure_file(bindings/cpp/cmake/cinecamConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/cinecamConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/cinecamConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/cinecamConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/cinecamConfigVersion.cmake"
  DESTINATION "${_cinecam_cmake_dir}")
configure_file(bindings/cpp/cinecam.pc.in "${CMAKE_CURRENT_BINARY_DIR}/cinecam.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/cinecam.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
