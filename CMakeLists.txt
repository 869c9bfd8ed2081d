cmake_minimum_required(VERSION 3.16)
project(ontological_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp roslib std_msgs geometry_msgs nav_msgs visualization_msgs tf2_ros tf2_msgs actionlib actionlib_msgs
  message_generation)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SWIPL REQUIRED swipl)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ompl REQUIRED)
pkg_check_modules(ODE REQUIRED ode)

catkin_python_setup()

add_message_files(DIRECTORY msg FILES
  BodyFacts.msg ManipulationRegion.msg ObjectAction.msg ObjectClass.msg RegionValidity.msg PlanBody.msg PlanRegion.msg
  ObjectEffectiveClass.msg GoalInfeasibility.msg ClearingStep.msg ManipulationStep.msg PlaceRegion.msg)
add_service_files(DIRECTORY srv FILES
  PrologQuery.srv PrologNextSolution.srv PrologFinish.srv
  ObjectClassification.srv ActionType.srv DetermineGoalRegion.srv ValidRegion.srv
  ManipulationRegions.srv TaskKnowledge.srv UpdateWorld.srv LoadScene.srv Plan.srv EffectiveClass.srv
  GoalInfeasible.srv ClearingPlan.srv GraspRegions.srv PlaceRegions.srv)
add_action_files(DIRECTORY action FILES Plan.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs actionlib_msgs)

# Headers of the reasoner's library name SWI-Prolog's (its library is found by the dynamic linker).
set(swipl_headers_INCLUDE_DIRS ${SWIPL_INCLUDE_DIRS})
# Another package uses the core with find_package(catkin REQUIRED COMPONENTS ontological_planner): the headers of
# the core (ROS-free), of the in-process Prolog reasoner and of the ROS layer, and their libraries.
catkin_package(
  INCLUDE_DIRS planner_node/core/include planner_node/ros/include reasoner/include
  LIBRARIES op_core op_scene op_reasoning op_ros
  CATKIN_DEPENDS message_runtime roscpp std_msgs geometry_msgs nav_msgs visualization_msgs tf2_ros tf2_msgs actionlib
    actionlib_msgs
  DEPENDS OMPL swipl_headers)

# ---------------------------------------------------------------- the core's reasoner interface (header-only)
add_library(op_reasoner_interface INTERFACE)
target_include_directories(op_reasoner_interface INTERFACE planner_node/core/include)

# ---------------------------------------------------------------- in-process reasoner: Prolog (ROS-free)
add_library(op_reasoning
  reasoner/src/prolog_engine.cpp
  reasoner/src/prolog_reasoner.cpp)
target_include_directories(op_reasoning PUBLIC reasoner/include ${SWIPL_INCLUDE_DIRS})
target_link_directories(op_reasoning PUBLIC ${SWIPL_LIBRARY_DIRS})
target_link_libraries(op_reasoning PUBLIC op_reasoner_interface ${SWIPL_LIBRARIES})

# ---------------------------------------------------------------- scenes: scene.yaml + URDFs (ROS-free, no physics)
add_library(op_scene
  planner_node/core/src/scene.cpp
  planner_node/core/src/planar_geometry.cpp)
target_include_directories(op_scene PUBLIC planner_node/core/include ${urdfdom_INCLUDE_DIRS})
target_link_libraries(op_scene PUBLIC ${urdfdom_LIBRARIES} yaml-cpp)

# ---------------------------------------------------------------- physics/knowledge/planning core (ROS-free)
add_library(op_core
  planner_node/core/src/abstract_knowledge.cpp
  planner_node/core/src/knowledge_rules.cpp
  planner_node/core/src/knowledge_instantiator.cpp
  planner_node/core/src/physics_world.cpp
  planner_node/core/src/ode_random.cpp
  planner_node/core/src/world_state_space.cpp
  planner_node/core/src/state_arena.cpp
  planner_node/core/src/bump_arena.cpp
  planner_node/core/src/knowledge_propagator.cpp
  planner_node/core/src/expansion_pipeline.cpp
  planner_node/core/src/batch_est.cpp
  planner_node/core/src/batch_pdst.cpp
  planner_node/core/src/batch_kpiece1.cpp
  planner_node/core/src/batch_rrt.cpp
  planner_node/core/src/state_guided_sst.cpp
  planner_node/core/src/planning_setup.cpp
  planner_node/core/src/push_guidance.cpp
  planner_node/core/src/carry_guidance.cpp
  planner_node/core/src/plan_explanation.cpp
  planner_node/core/src/knowledge_goal.cpp
  planner_node/core/src/knowledge_control_sampler.cpp
  planner_node/core/src/motion_planner.cpp)
target_include_directories(op_core PUBLIC planner_node/core/include ${OMPL_INCLUDE_DIRS} ${ODE_INCLUDE_DIRS}
  /usr/include/eigen3)
target_compile_definitions(op_core PUBLIC ${ODE_CFLAGS_OTHER})
target_link_libraries(op_core PUBLIC op_reasoner_interface op_scene ${OMPL_LIBRARIES} ${ODE_LIBRARIES} ${CMAKE_DL_LIBS})

# ---------------------------------------------------------------- planner-side ROS layer and nodes
add_library(op_ros
  planner_node/ros/src/ros_reasoner_client.cpp)
target_include_directories(op_ros PUBLIC planner_node/ros/include ${catkin_INCLUDE_DIRS})
target_link_libraries(op_ros PUBLIC op_core ${catkin_LIBRARIES})
add_dependencies(op_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(formulate_ontology planner_node/ros/src/formulate_ontology_node.cpp)
target_link_libraries(formulate_ontology op_ros)

add_executable(planner_node planner_node/ros/src/planner_node.cpp planner_node/ros/src/planner_services.cpp
  planner_node/ros/src/plan_visualization.cpp)
target_include_directories(planner_node PRIVATE reasoner/include)
target_link_libraries(planner_node op_ros)

# ---------------------------------------------------------------- reasoner node
add_executable(reasoner_node
  reasoner/src/reasoner_node.cpp
  reasoner/src/reasoner_services.cpp)
target_include_directories(reasoner_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(reasoner_node op_reasoning op_scene ${catkin_LIBRARIES})
add_dependencies(reasoner_node ${PROJECT_NAME}_generate_messages_cpp)

add_executable(reasoner_benchmark test/benchmark/reasoner_latency.cpp)
target_include_directories(reasoner_benchmark PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(reasoner_benchmark ${catkin_LIBRARIES})
add_dependencies(reasoner_benchmark ${PROJECT_NAME}_generate_messages_cpp)

add_executable(propagation_benchmark test/benchmark/propagation_benchmark.cpp)
target_include_directories(propagation_benchmark PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(propagation_benchmark op_core op_reasoning ${catkin_LIBRARIES})

add_executable(task_reasoning_benchmark test/benchmark/task_reasoning_benchmark.cpp)
target_include_directories(task_reasoning_benchmark PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(task_reasoning_benchmark op_reasoning op_scene ${catkin_LIBRARIES})

add_executable(plan_once test/benchmark/plan_once.cpp)
target_include_directories(plan_once PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(plan_once op_core op_reasoning ${catkin_LIBRARIES})

# ---------------------------------------------------------------- install space: programs, libraries, headers, data
# make's workspace links the package's entries: install copies the files from where they are, not the links.
get_filename_component(PACKAGE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/package.xml" REALPATH)
get_filename_component(PACKAGE_FILES "${PACKAGE_FILES}" DIRECTORY)
catkin_install_python(PROGRAMS scripts/plan scripts/plot_plan scripts/query scripts/reasoner_soak scripts/screenshot
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS reasoner_node planner_node plan_once formulate_ontology
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS op_reasoning op_scene op_core op_ros
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY ${PACKAGE_FILES}/planner_node/core/include/ ${PACKAGE_FILES}/planner_node/ros/include/
  ${PACKAGE_FILES}/reasoner/include/
  DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION}
  PATTERN "*_services.h" EXCLUDE PATTERN "plan_visualization.h" EXCLUDE)
install(DIRECTORY ${PACKAGE_FILES}/reasoner/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/reasoner
  FILES_MATCHING PATTERN "*.pl" PATTERN "test_*.pl" EXCLUDE PATTERN "src" EXCLUDE PATTERN "include" EXCLUDE)
install(DIRECTORY ${PACKAGE_FILES}/launch ${PACKAGE_FILES}/owl ${PACKAGE_FILES}/scenes ${PACKAGE_FILES}/config
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------- tests
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  catkin_add_gtest(test_prolog_reasoner test/test_prolog_reasoner.cpp)
  target_link_libraries(test_prolog_reasoner op_reasoning op_core)
  target_compile_definitions(test_prolog_reasoner PRIVATE SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_add_gtest(test_scene test/test_scene.cpp)
  target_link_libraries(test_scene op_scene gtest_main)
  target_compile_definitions(test_scene PRIVATE SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  foreach(core_test test_physics test_knowledge_rules test_knowledge_instantiator test_motion_planner test_batch_rrt test_batch_kpiece1 test_batch_est test_batch_pdst
                    test_expansion_pipeline test_nearest_neighbors
                    test_state_guided_sst
                    test_guidance test_carrying
                    test_push_guidance)
    catkin_add_gtest(${core_test} test/${core_test}.cpp)
    target_link_libraries(${core_test} op_core op_reasoning gtest_main)
    target_compile_definitions(${core_test} PRIVATE SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()

  catkin_run_tests_target(plunit reasoner plunit-reasoner.xml
    COMMAND "swipl ${CMAKE_CURRENT_SOURCE_DIR}/test/run_plunit.pl ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/plunit-reasoner.xml")
  catkin_run_tests_target(owl rdflib owl-rdflib.xml
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_owl_rdflib.py ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/owl-rdflib.xml")

  catkin_run_tests_target(dependencies rosdep dependencies-rosdep.xml
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_dependencies.py ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/dependencies-rosdep.xml")

  catkin_run_tests_target(install space install-space.xml
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_install_space.py ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/install-space.xml")

  catkin_run_tests_target(rviz screenshot rviz-screenshot.xml
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_screenshot.py ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rviz-screenshot.xml"
    DEPENDENCIES reasoner_node planner_node)

  catkin_run_tests_target(benchmark smoke benchmark-smoke.xml
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_benchmark_smoke.py ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/benchmark-smoke.xml"
    DEPENDENCIES plan_once)

  catkin_run_tests_target(benchmark threads benchmark-threads.xml
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_benchmark_threads.py ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/benchmark-threads.xml"
    DEPENDENCIES plan_once)

  catkin_run_tests_target(report failures report-failures.xml
    COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_report_failures.py ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/report-failures.xml")

  add_rostest_gtest(test_reasoner_services test/reasoner_services.test test/test_reasoner_services.cpp)
  target_link_libraries(test_reasoner_services op_ros ${catkin_LIBRARIES})
  add_dependencies(test_reasoner_services ${PROJECT_NAME}_generate_messages_cpp reasoner_node)
  add_rostest(test/reasoner_rospy.test DEPENDENCIES reasoner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/planner.test DEPENDENCIES reasoner_node planner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/reasoner_fuzz.test DEPENDENCIES reasoner_node formulate_ontology ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/node_faults.test DEPENDENCIES reasoner_node planner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/namespaces.test DEPENDENCIES reasoner_node planner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/json_prolog.test DEPENDENCIES reasoner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/plan_action.test DEPENDENCIES reasoner_node planner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rviz_output.test DEPENDENCIES reasoner_node planner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/rviz_carrying.test DEPENDENCIES reasoner_node planner_node ${PROJECT_NAME}_generate_messages_py)
  add_rostest(test/tutorial.test DEPENDENCIES reasoner_node planner_node ${PROJECT_NAME}_generate_messages_py)
endif()
