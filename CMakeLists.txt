cmake_minimum_required(VERSION 3.10)
project(drift_seakeeping CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs diagnostic_updater
  tf2 tf2_ros tf2_geometry_msgs message_generation std_srvs dynamic_reconfigure)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

add_message_files(FILES FrequencyCoefficients.msg SeaState.msg MotionAmplitudes.msg
  CriterionStatus.msg PointMotions.msg OperabilityMap.msg DirectionalSpectrum.msg)
add_service_files(FILES ComputeCoefficients.srv ComputeMotions.srv ComputeOperability.srv)
generate_messages(DEPENDENCIES std_msgs)
generate_dynamic_reconfigure_options(cfg/Seakeeping.cfg)  # runtime changes of the node

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_mesh ${PROJECT_NAME}_ros
  CATKIN_DEPENDS roscpp std_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs diagnostic_updater
                 tf2 tf2_ros tf2_geometry_msgs message_runtime std_srvs dynamic_reconfigure
  DEPENDS EIGEN3)

# ---------------------------------------------------------------------------------------------
# ROS-free core: all hydrodynamics, C++17 + Eigen only (no ROS headers, no YAML).
# Files follow the data flow hull -> sections -> section solver -> strip synthesis -> motions.
# One file per stage; the glob keeps parallel work from colliding on this list (CONFIGURE_DEPENDS
# re-globs on every build).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/core/methods/*/*.cpp)
add_library(${PROJECT_NAME}_core ${CORE_SOURCES})
target_include_directories(${PROJECT_NAME}_core PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(${PROJECT_NAME}_core PUBLIC Threads::Threads)
# complex arithmetic without the C99 inf/nan recovery (no infinities arise in the kernels)
target_compile_options(${PROJECT_NAME}_core PRIVATE -fcx-limited-range)

# YAML front end (hull files for the CLI, benchmarks and tests): converts YAML documents into the
# core's ROS-free ConfigNode tree; the ROS node converts XmlRpc parameters into the same tree.
file(GLOB YAML_SOURCES CONFIGURE_DEPENDS src/yaml/*.cpp)
if(YAML_SOURCES)
  add_library(${PROJECT_NAME}_yaml ${YAML_SOURCES})
  target_link_libraries(${PROJECT_NAME}_yaml PUBLIC ${PROJECT_NAME}_core ${YAML_CPP_LIBRARIES})
  set(DS_YAML_LIBRARY ${PROJECT_NAME}_yaml)
endif()

# Mesh hulls (src/mesh, docs/reference/HULL_FORMAT.md): STL/OBJ/PLY through assimp into the core's
# TriangleMesh (mesh_hull.hpp); also reads hull files whose hull is `mesh:` (needs the YAML lib).
find_package(assimp REQUIRED)
file(GLOB MESH_SOURCES CONFIGURE_DEPENDS src/mesh/*.cpp)
add_library(${PROJECT_NAME}_mesh ${MESH_SOURCES})
target_link_libraries(${PROJECT_NAME}_mesh PUBLIC ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} assimp::assimp)

# Command-line tool (rosrun drift_seakeeping drift_seakeeping_cli ...)
# Its objects are a library of their own so that the tests link them again with a test-only
# method (test/methods/) without compiling them twice.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_library(drift_seakeeping_cli_objects OBJECT ${CLI_SOURCES})
target_link_libraries(drift_seakeeping_cli_objects PUBLIC ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} ${PROJECT_NAME}_mesh)
# `operability --png` runs scripts/plot_operability.py from the source tree (the checkout's path
# on that one file only, so that the others' objects do not depend on it)
set_source_files_properties(src/cli/command_operability.cpp PROPERTIES
  COMPILE_DEFINITIONS DS_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
add_executable(drift_seakeeping_cli $<TARGET_OBJECTS:drift_seakeeping_cli_objects>)
target_link_libraries(drift_seakeeping_cli ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} ${PROJECT_NAME}_mesh)

# Benchmarks: print timings, never asserted in tests.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
add_executable(drift_seakeeping_bench ${BENCH_SOURCES})
target_link_libraries(drift_seakeeping_bench ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} ${PROJECT_NAME}_mesh)
# the checkout's config/ (test/checkout_paths.hpp): one small library holds its absolute path
add_library(ds_checkout_paths STATIC test/checkout_paths.cpp)
target_compile_definitions(ds_checkout_paths PRIVATE DS_CHECKOUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(drift_seakeeping_bench PRIVATE test)
target_compile_options(drift_seakeeping_bench PRIVATE -include checkout_paths.hpp)
target_link_libraries(drift_seakeeping_bench ds_checkout_paths)

install(TARGETS ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} ${PROJECT_NAME}_mesh drift_seakeeping_cli drift_seakeeping_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
set_target_properties(drift_seakeeping_cli drift_seakeeping_bench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch docs DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------------------------------------
# ROS node: a thin layer over the core (src/ros, include/drift_seakeeping/ros, docs/reference/ROS_INTERFACE.md).
# The core is in namespace drift_seakeeping::core, the generated messages in drift_seakeeping;
# conversions.cpp is the one unit that turns core results into messages.
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
list(REMOVE_ITEM ROS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/drift_seakeeping_node.cpp)
add_library(${PROJECT_NAME}_ros ${ROS_SOURCES})
target_include_directories(${PROJECT_NAME}_ros PUBLIC include
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION} ${catkin_INCLUDE_DIRS})
# log4cxx: logger_services.cpp lists the loggers through it directly (rosconsole's backend)
target_link_libraries(${PROJECT_NAME}_ros PUBLIC ${PROJECT_NAME}_core ${PROJECT_NAME}_mesh ${catkin_LIBRARIES} log4cxx)
add_dependencies(${PROJECT_NAME}_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg
  ${catkin_EXPORTED_TARGETS})

add_executable(drift_seakeeping_node src/ros/drift_seakeeping_node.cpp)
target_link_libraries(drift_seakeeping_node ${PROJECT_NAME}_ros)
set_target_properties(drift_seakeeping_node PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS ${PROJECT_NAME}_ros drift_seakeeping_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/latency_benchmark.py scripts/demo.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# ROS node section end

# ---------------------------------------------------------------------------------------------
# Tests: plain gtest for the core (no ROS master), rostest for the node.
if(CATKIN_ENABLE_TESTING)
  set(DS_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/test/data)
  set(DS_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)
  include_directories(test)  # test_helpers.hpp, shared by the core and ROS tests
  # every test source sees DS_CONFIG_DIR and DS_TEST_DATA_DIR from test/checkout_paths.hpp, whose
  # library alone is compiled with the checkout's path (ccache then shares the tests' objects)
  add_compile_options(-include checkout_paths.hpp)
  link_libraries(ds_checkout_paths)
  file(GLOB CORE_TESTS CONFIGURE_DEPENDS test/core/test_*.cpp)
  foreach(core_test_file ${CORE_TESTS})
    get_filename_component(core_test ${core_test_file} NAME_WE)
    catkin_add_gtest(${core_test} ${core_test_file})
    target_link_libraries(${core_test} ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} gtest_main)
  endforeach()
  # mesh hulls through assimp (STL round trip of the S-175, mesh hull files)
  catkin_add_gtest(test_mesh_import test/mesh/test_mesh_import.cpp)
  target_link_libraries(test_mesh_import ${PROJECT_NAME}_mesh gtest_main)
  # the CLI's argument parsing (src/cli/cli_args.cpp) against the core's messages
  catkin_add_gtest(test_cli_args test/cli/test_cli_args.cpp src/cli/cli_args.cpp)
  target_include_directories(test_cli_args PRIVATE src/cli)
  target_link_libraries(test_cli_args ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} ${PROJECT_NAME}_mesh gtest_main)
  # A method added in one folder (test/methods/oblique_strips/, its registry line included) runs
  # through the CLI, an export and the node's services: the package's CLI and node linked again
  # with it (docs/reference/ARCHITECTURE.md, "Adding a method").
  add_executable(drift_seakeeping_cli_added_method EXCLUDE_FROM_ALL
    $<TARGET_OBJECTS:drift_seakeeping_cli_objects> test/methods/oblique_strips/oblique_strips_method.cpp)
  target_link_libraries(drift_seakeeping_cli_added_method ${PROJECT_NAME}_core ${DS_YAML_LIBRARY} ${PROJECT_NAME}_mesh)
  add_executable(drift_seakeeping_node_added_method EXCLUDE_FROM_ALL
    src/ros/drift_seakeeping_node.cpp test/methods/oblique_strips/oblique_strips_method.cpp)
  target_link_libraries(drift_seakeeping_node_added_method ${PROJECT_NAME}_ros)
  set_target_properties(drift_seakeeping_cli_added_method drift_seakeeping_node_added_method PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  add_dependencies(tests drift_seakeeping_cli_added_method drift_seakeeping_node_added_method)
  add_test(NAME test_added_method_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/methods/test_added_method_cli.py
            --cli $<TARGET_FILE:drift_seakeeping_cli_added_method> --hull ${DS_CONFIG_DIR}/s175.yaml)
  # the core's include graph has no cycles and keeps the layer order of docs/reference/ARCHITECTURE.md
  add_test(NAME test_layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.py)
  set_tests_properties(test_layers PROPERTIES LABELS unit)
  # the example outputs quoted in README.md and docs/ are the code's (scripts/generate_doc_examples.py)
  add_test(NAME test_doc_examples
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/generate_doc_examples.py --check
            --cli $<TARGET_FILE:drift_seakeeping_cli>)
  set_tests_properties(test_doc_examples PROPERTIES TIMEOUT 600)
  # the relative links of README.md, CHANGELOG.md and docs/**.md and every cited docs/ path resolve
  add_test(NAME test_doc_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_doc_links.py)
  set_tests_properties(test_doc_links PROPERTIES LABELS unit TIMEOUT 60)
  # the cost bound of the doors covers the variants of `motions --spread`: 16 frequencies near
  # omega_e = 0 are within asm's bound but not within the drift correction's (docs/validation/RELIABILITY.md)
  # simulate-motions --point: the point's heave and sway against the kinematics of the record at G
  add_test(NAME test_cli_point_record
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/test_cli_point_record.py
            --cli $<TARGET_FILE:drift_seakeeping_cli> --hull ${DS_CONFIG_DIR}/s175.yaml
            --sea ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/bow_quartering_sea.yaml)
  add_test(NAME test_cli_spread_cost_bound
    COMMAND $<TARGET_FILE:drift_seakeeping_cli> motions --hull ${DS_CONFIG_DIR}/s175.yaml --method asm --speed 41.4
            --drift-deg 30 --heading-deg 0 --omega 0.05:0.125:0.005 --no-cache --spread)
  set_tests_properties(test_cli_spread_cost_bound PROPERTIES
    PASS_REGULAR_EXPRESSION "wave_frequencies: 16 frequencies meet the ship .* drift_correction on 30 strips of 24 panels allows 15 per request")
  # ROS node tests: gtests without a master (parameters, conversions, input tracker) and rostests
  # of the running node (each .test starts its own master).
  catkin_add_gtest(test_ros_parameters test/ros/test_ros_parameters.cpp)
  target_link_libraries(test_ros_parameters ${PROJECT_NAME}_ros ${DS_YAML_LIBRARY} gtest_main)
  catkin_add_gtest(test_input_tracker test/ros/test_input_tracker.cpp)
  target_link_libraries(test_input_tracker ${PROJECT_NAME}_ros gtest_main)
  catkin_add_gtest(test_ros_conversions test/ros/test_ros_conversions.cpp)
  target_link_libraries(test_ros_conversions ${PROJECT_NAME}_ros gtest_main)
  catkin_add_gtest(test_node_health test/ros/test_node_health.cpp)
  target_link_libraries(test_node_health ${PROJECT_NAME}_ros gtest_main)
  catkin_add_gtest(test_navigation_input test/ros/test_navigation_input.cpp)
  target_link_libraries(test_navigation_input ${PROJECT_NAME}_ros gtest_main)
  catkin_add_gtest(test_prediction_priority test/ros/test_prediction_priority.cpp)
  target_link_libraries(test_prediction_priority ${PROJECT_NAME}_ros gtest_main)
  catkin_add_gtest(test_sea_state_estimation_input test/ros/test_sea_state_estimation_input.cpp)
  target_link_libraries(test_sea_state_estimation_input ${PROJECT_NAME}_ros ${DS_YAML_LIBRARY} gtest_main)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_node_interface test/ros/node_interface.test
    test/ros/test_node_interface.cpp)
  target_link_libraries(test_node_interface ${PROJECT_NAME}_ros ${DS_YAML_LIBRARY})
  add_rostest_gtest(test_node_operability test/ros/node_operability.test test/ros/test_node_operability.cpp)
  target_link_libraries(test_node_operability ${PROJECT_NAME}_ros ${DS_YAML_LIBRARY})
  add_rostest_gtest(test_node_tf test/ros/node_tf.test test/ros/test_node_tf.cpp)
  target_link_libraries(test_node_tf ${PROJECT_NAME}_ros)
  # Odometry / TwistStamped / current inputs; frames from tf2_ros static_transform_publisher
  add_rostest_gtest(test_node_navigation test/ros/node_navigation.test test/ros/test_node_navigation.cpp)
  target_link_libraries(test_node_navigation ${PROJECT_NAME}_ros)
  add_rostest_gtest(test_node_bad_parameters test/ros/node_bad_parameters.test test/ros/test_node_bad_parameters.cpp)
  target_link_libraries(test_node_bad_parameters ${catkin_LIBRARIES})
  target_include_directories(test_node_bad_parameters PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_node_bad_parameters PRIVATE DS_NODE_BINARY="$<TARGET_FILE:drift_seakeeping_node>")
  add_dependencies(test_node_bad_parameters drift_seakeeping_node)
  add_rostest_gtest(test_node_robustness test/ros/node_robustness.test test/ros/test_node_robustness.cpp)
  target_link_libraries(test_node_robustness ${PROJECT_NAME}_ros)
  target_compile_definitions(test_node_robustness PRIVATE DS_NODE_BINARY="$<TARGET_FILE:drift_seakeeping_node>")
  add_dependencies(test_node_robustness drift_seakeeping_node ${PROJECT_NAME}_generate_messages_cpp)
  # a real master restart: the test starts and restarts its own roscore (not rostest's)
  add_test(NAME test_node_master_restart
    COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_master_restart.py
            $<TARGET_FILE:drift_seakeeping_node> ${DS_CONFIG_DIR})
  add_rostest_gtest(test_node_launch_config test/ros/node_launch_config.test test/ros/test_node_launch_config.cpp)
  target_link_libraries(test_node_launch_config ${PROJECT_NAME}_ros)
  add_rostest_gtest(test_node_spread test/ros/node_spread.test test/ros/test_node_spread.cpp)
  target_link_libraries(test_node_spread ${PROJECT_NAME}_ros ${DS_YAML_LIBRARY})
  # the test-only method through the node's services (drift_seakeeping_node_added_method above)
  add_rostest_gtest(test_node_added_method test/methods/node_added_method.test test/methods/test_node_added_method.cpp
    test/methods/oblique_strips/oblique_strips_method.cpp)
  target_link_libraries(test_node_added_method ${PROJECT_NAME}_ros ${DS_YAML_LIBRARY})
  add_dependencies(test_node_added_method drift_seakeeping_node_added_method)
  # the on-line sea-state estimate: a simulated IMU record published faster than real time
  add_rostest_gtest(test_node_sea_state test/ros/node_sea_state.test test/ros/test_node_sea_state.cpp)
  target_link_libraries(test_node_sea_state ${PROJECT_NAME}_ros ${DS_YAML_LIBRARY})
  add_rostest(test/ros/node_sea_state_tf.test DEPENDENCIES test_node_sea_state)  # same binary, pose from tf2
  add_rostest(test/ros/node_sea_state_topic.test DEPENDENCIES test_node_sea_state)  # ~sea_state_source topic
  # Fuzzing (docs/validation/RELIABILITY.md): scripts/run_fuzz.sh build (run_tests.sh does it) makes
  # build-fuzz/; each fuzz target then runs DS_FUZZ_SECONDS under ASan/UBSan. A crash, leak, hang
  # or UB report fails the test. The same build holds every core gtest under ASan/UBSan: each runs
  # again as asan_<name> (a memory error, leak or UB report aborts it).
  # ctest fuzzes with a fixed seed, so that CI repeats the runs made before a commit (a random
  # seed let CI find new inputs at random: RELIABILITY.md); explore with run_fuzz.sh fuzz TARGET.
  set(DS_FUZZ_SECONDS 20 CACHE STRING "seconds per fuzz target in ctest")
  set(DS_FUZZ_SEED 1 CACHE STRING "libFuzzer seed of the ctest fuzz runs")
  foreach(fuzz_target fuzz_hull_yaml fuzz_contour_csv fuzz_section_geometry fuzz_request_validation)
    add_test(NAME ${fuzz_target}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/run_fuzz.sh fuzz ${fuzz_target} ${DS_FUZZ_SECONDS} ${DS_FUZZ_SEED})
    set_tests_properties(${fuzz_target} PROPERTIES TIMEOUT 300)
  endforeach()
  # test/sanitizer_selection.cmake: the heavy physics sweeps the sanitizer re-run leaves out
  # (they repeat at many more points code that other gtests run under ASan: docs/validation/RELIABILITY.md)
  include(test/sanitizer_selection.cmake)
  foreach(core_test_file ${CORE_TESTS})
    get_filename_component(core_test ${core_test_file} NAME_WE)
    if(core_test IN_LIST DS_SANITIZER_SKIP_BINARIES)
      continue()
    endif()
    set(asan_filter)
    if(DEFINED DS_SANITIZER_SKIP_${core_test})
      string(REPLACE ";" ":" asan_filter "--gtest_filter=-${DS_SANITIZER_SKIP_${core_test}}")
    endif()
    add_test(NAME asan_${core_test} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/run_fuzz.sh gtest ${core_test} ${asan_filter})
    set_tests_properties(asan_${core_test} PROPERTIES TIMEOUT 600)
  endforeach()

  # Labels for ctest -L / -LE (DEVELOPERS.md, "Build and test"), given after every registration
  # above, so that a test added there is labelled without touching this block: unit (gtests of
  # the core, YAML and mesh libraries), node (gtests of src/ros, rostests, tests of the node
  # binary), fuzz (fuzz_*), sanitizer (asan_*), and slow on the longest plain tests, which
  # `scripts/run_tests.sh --quick` leaves out. COST orders a fresh clone's first `ctest -j` longest
  # first (later runs use ctest's measured times).
  set(DS_SLOW_TESTS test_drift_lattice test_asm_drift_continuity test_bounded_cost)
  get_property(ds_tests DIRECTORY PROPERTY TESTS)
  foreach(ds_test ${ds_tests})
    set(ds_labels)
    set(ds_cost 1)
    string(REGEX REPLACE "^_ctest_${PROJECT_NAME}_gtest_" "" ds_target ${ds_test})
    if(ds_test MATCHES "^asan_")
      set(ds_labels sanitizer)
      set(ds_cost 20)
    elseif(ds_test MATCHES "^fuzz_")
      set(ds_labels fuzz)
      set(ds_cost 30)
    elseif(ds_test MATCHES "_rostest_" OR ds_test MATCHES "^test_node_")
      set(ds_labels node)
      set(ds_cost 10)
    elseif(NOT ds_target STREQUAL ds_test AND TARGET ${ds_target})
      get_target_property(ds_sources ${ds_target} SOURCES)
      if(ds_sources MATCHES "test/ros/")
        set(ds_labels node)
      else()
        set(ds_labels unit)
      endif()
    endif()
    if(ds_target IN_LIST DS_SLOW_TESTS)
      list(APPEND ds_labels slow)
      set(ds_cost 40)
    endif()
    string(REGEX REPLACE "^asan_" "" ds_asan_target ${ds_test})
    if(ds_test MATCHES "^asan_" AND ds_asan_target IN_LIST DS_SLOW_TESTS)
      set(ds_cost 80)
    endif()
    if(ds_labels)
      set_tests_properties(${ds_test} PROPERTIES LABELS "${ds_labels}" COST ${ds_cost})
    endif()
  endforeach()
endif()
