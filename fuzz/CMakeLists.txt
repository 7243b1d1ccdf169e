# Fuzz targets and sanitizer test build (docs/validation/RELIABILITY.md). A separate CMake project, built
# with clang by scripts/run_fuzz.sh into build-fuzz/ (not part of the catkin build):
#   fuzz_hull_yaml          YAML text -> ConfigNode -> parseHullDescription (hull file parser)
#   fuzz_contour_csv        contour CSV text -> parseContourCsv -> validatedContour -> makePanels
#   fuzz_section_geometry   binary points -> validatedContour -> makePanels -> SectionSolver
#   fuzz_request_validation YAML text -> node parameters (parseNodeOptions) and binary requests
#                           -> SeakeepingModel::checkRequest, checkSeaState
# Every target runs under ASan + UBSan with -fno-sanitize-recover=undefined, so a crash, a leak
# or any UB report ends the run with a non-zero status.
# With -DDS_SANITIZE_TESTS=ON it also builds the core gtests (test/core) under ASan/UBSan.
cmake_minimum_required(VERSION 3.10)
project(drift_seakeeping_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# -O1 with line tables: the usual fuzzing build (fast to compile, readable stacks); no NDEBUG,
# so Eigen's index and size assertions are active as well.
set(CMAKE_BUILD_TYPE Fuzz)
set(CMAKE_CXX_FLAGS_FUZZ "-O1 -gline-tables-only")
option(DS_FUZZ "build the libFuzzer targets" ON)
option(DS_SANITIZE_TESTS "build the core gtests under ASan/UBSan" OFF)
option(DS_SANITIZE_ALL "with DS_SANITIZE_TESTS: also the sweeps of test/sanitizer_selection.cmake" OFF)

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

set(SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${SANITIZERS})
# The line tables name the sources relative to the checkout, so that ccache (CCACHE_BASEDIR, set by
# the scripts) shares this build's objects between checkouts: with debug information and without
# the map it hashes the build directory, and a fresh clone compiled everything again.
add_compile_options(-fdebug-prefix-map=${ROOT}=.)
add_link_options(-fsanitize=address,undefined)
if(DS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

file(GLOB CORE_SOURCES ${ROOT}/src/core/*.cpp ${ROOT}/src/core/methods/*/*.cpp)
add_library(ds_core STATIC ${CORE_SOURCES} ${ROOT}/src/yaml/yaml_config.cpp)
target_include_directories(ds_core PUBLIC ${ROOT}/include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(ds_core PUBLIC ${YAML_CPP_LIBRARIES} Threads::Threads)
# the checkout's config/ and test/data/ (test/checkout_paths.hpp) for the fuzz targets and gtests:
# only this small library is compiled with the checkout's path
add_library(ds_checkout_paths STATIC ${ROOT}/test/checkout_paths.cpp)
target_compile_definitions(ds_checkout_paths PRIVATE DS_CHECKOUT_DIR="${ROOT}")

if(DS_FUZZ)
  # mesh hulls (hull: {mesh: ...}) through assimp, as the CLI and the node read them
  find_package(assimp REQUIRED)
  add_library(ds_mesh STATIC ${ROOT}/src/mesh/mesh_import.cpp)
  target_link_libraries(ds_mesh PUBLIC ds_core assimp::assimp)
  add_library(ds_cli STATIC ${ROOT}/src/cli/contour_csv.cpp ${ROOT}/src/cli/cli_args.cpp)
  target_include_directories(ds_cli PUBLIC ${ROOT}/src/cli)
  target_link_libraries(ds_cli PUBLIC ds_core ds_mesh)
  # the node's parameter conversion (src/ros/parameters.cpp): ROS headers, roscpp only linked.
  # Its options hold a SeaState message: the header is generated here as catkin generates it.
  set(DS_MSG_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/msg_include)
  add_custom_command(OUTPUT ${DS_MSG_INCLUDE}/drift_seakeeping/SeaState.h
    COMMAND /usr/bin/python3 /usr/lib/gencpp/gen_cpp.py ${ROOT}/msg/SeaState.msg
      -Idrift_seakeeping:${ROOT}/msg -Istd_msgs:/usr/share/std_msgs/msg -p drift_seakeeping
      -o ${DS_MSG_INCLUDE}/drift_seakeeping -e /usr/share/gencpp
    DEPENDS ${ROOT}/msg/SeaState.msg)
  add_custom_target(ds_messages DEPENDS ${DS_MSG_INCLUDE}/drift_seakeeping/SeaState.h)
  add_library(ds_ros_parameters STATIC ${ROOT}/src/ros/parameters.cpp ${ROOT}/src/ros/sea_state_estimation_options.cpp)
  add_dependencies(ds_ros_parameters ds_messages)
  target_include_directories(ds_ros_parameters PUBLIC /usr/include/xmlrpcpp ${DS_MSG_INCLUDE})
  target_link_libraries(ds_ros_parameters PUBLIC ds_core ds_mesh roscpp xmlrpcpp rosconsole cpp_common rostime)

  foreach(target fuzz_hull_yaml fuzz_contour_csv fuzz_section_geometry fuzz_request_validation)
    add_executable(${target} ${target}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_include_directories(${target} PRIVATE ${ROOT}/test)
    target_compile_options(${target} PRIVATE -include checkout_paths.hpp)
    target_link_libraries(${target} ds_checkout_paths)
  endforeach()
  target_link_libraries(fuzz_hull_yaml ds_core)
  target_link_libraries(fuzz_contour_csv ds_cli)
  target_link_libraries(fuzz_section_geometry ds_core)
  target_link_libraries(fuzz_request_validation ds_ros_parameters)
endif()

if(DS_SANITIZE_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  file(GLOB CORE_TESTS ${ROOT}/test/core/test_*.cpp)
  if(NOT DS_SANITIZE_ALL)
    include(${ROOT}/test/sanitizer_selection.cmake)   # the sweeps the sanitizer run leaves out
  endif()
  foreach(test_file ${CORE_TESTS})
    get_filename_component(name ${test_file} NAME_WE)
    if(name IN_LIST DS_SANITIZER_SKIP_BINARIES)
      continue()
    endif()
    add_executable(${name} ${test_file})
    target_include_directories(${name} PRIVATE ${ROOT}/test)
    target_link_libraries(${name} ds_core ds_checkout_paths GTest::GTest GTest::Main)
    target_compile_options(${name} PRIVATE -include checkout_paths.hpp)  # DS_CONFIG_DIR, DS_TEST_DATA_DIR
    set(filter)
    if(DEFINED DS_SANITIZER_SKIP_${name})
      string(REPLACE ";" ":" filter "--gtest_filter=-${DS_SANITIZER_SKIP_${name}}")
    endif()
    add_test(NAME ${name} COMMAND ${name} ${filter})
  endforeach()
endif()
