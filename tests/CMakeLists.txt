include(GoogleTest)

# Everything the suites share (tests/support/): probe components for kernel semantics, running
# schedules, device, physics and rendering helpers. The tests mirror the source tree.
find_package(PNG REQUIRED)
add_library(tactus_test_support STATIC support/probes.cpp support/run_helpers.cpp
            support/device_support.cpp support/viz_support.cpp support/record_files.cpp)
target_link_libraries(tactus_test_support PUBLIC tactus_app GTest::gtest
                      GTest::gmock PRIVATE PNG::PNG)
target_compile_definitions(tactus_test_support PUBLIC
  TACTUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TACTUS_BINARY="$<TARGET_FILE:tactus>")

add_executable(tactus_tests
  components/kernel/time_test.cpp
  components/kernel/value_test.cpp
  components/kernel/rng_test.cpp
  components/kernel/elaborate_test.cpp
  components/kernel/executor_test.cpp
  components/kernel/expect_test.cpp
  components/kernel/determinism_test.cpp
  components/kernel/schedule_errors_test.cpp
  components/kernel/config_test.cpp
  components/kernel/output_file_test.cpp
  components/kernel/records_test.cpp
  components/kernel/trace_test.cpp
  components/kernel/checkpoint_test.cpp
  components/kernel/external_test.cpp
  components/kernel/measure_test.cpp
  components/kernel/file_roles_test.cpp
  components/kernel/overrides_test.cpp
  components/physics/dynamics_test.cpp
  components/physics/solver_test.cpp
  components/physics/scene_limits_test.cpp
  components/physics/substeps_test.cpp
  components/physics/anchor_test.cpp
  components/physics/rotation_test.cpp
  components/physics/stacks_test.cpp
  components/physics/stacks_rubble_test.cpp
  components/physics/sleeping_contacts_test.cpp
  components/physics/tunnelling_test.cpp
  components/physics/rolling_test.cpp
  components/physics/bounce_test.cpp
  components/physics/softness_test.cpp
  components/physics/sim_hand_test.cpp
  components/physics/mesh_hand_test.cpp
  components/physics/sim_hand_run_test.cpp
  components/kernel/input_file_test.cpp
  components/signal/signal_test.cpp
  models/users/population_test.cpp
  models/users/reach_test.cpp
  models/users/roll_test.cpp
  models/users/roll_pinch_test.cpp
  models/users/roll_place_test.cpp
  models/users/pinch_round_test.cpp
  models/users/pinch_correction_test.cpp
  models/users/roll_round_test.cpp
  models/users/task_user_test.cpp
  models/users/tasks_test.cpp
  models/users/grip_site_test.cpp
  models/users/throw_test.cpp
  models/users/throw_sim_test.cpp)
target_link_libraries(tactus_tests PRIVATE tactus_test_support tactus_models tactus_users
                      GTest::gtest_main)
gtest_discover_tests(tactus_tests DISCOVERY_TIMEOUT 60)

# Geometry and model import, on real files (the bunny, Debian's assimp-testmodels).
add_executable(tactus_model_tests components/geometry/trimesh_test.cpp
                                 components/geometry/spatial_test.cpp
                                 models/scene/import_test.cpp
                                 models/scene/import_guard_test.cpp)
target_link_libraries(tactus_model_tests PRIVATE tactus_test_support tactus_models
                      GTest::gtest_main)
gtest_discover_tests(tactus_model_tests DISCOVERY_TIMEOUT 60)

# Devices: protocols, emulators, simulated models, adapters over real pseudo-terminals.
add_executable(tactus_device_tests
  components/devices/cyberglove_protocol_test.cpp components/devices/fastrak_protocol_test.cpp
  components/devices/calibration_test.cpp components/devices/contracts_test.cpp
  models/devices/cyberglove_emulator_test.cpp models/devices/fastrak_emulator_test.cpp
  models/devices/virtual_user_test.cpp models/devices/sensor_models_test.cpp
  models/devices/vibration_motor_test.cpp
  hw/adapters_test.cpp hw/faults_test.cpp hw/variants_test.cpp)
target_link_libraries(tactus_device_tests PRIVATE tactus_test_support tactus_hw
                      tactus_device_models GTest::gtest_main)
gtest_discover_tests(tactus_device_tests DISCOVERY_TIMEOUT 60)

# The record parsers and the schedule, scene and grasp loaders under libFuzzer (clang), a few
# seconds each (tests/fuzz/CMakeLists.txt).
add_test(NAME fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/fuzz 5)

# The virtual hand and the vibrotactile output.
add_executable(tactus_hand_tests
  components/hand/hand_model_test.cpp components/hand/joint_mapping_test.cpp
  components/hand/velocity_test.cpp components/hand/kinematics_test.cpp
  components/hand/hand_touch_test.cpp components/haptics/penetration_test.cpp)
target_link_libraries(tactus_hand_tests PRIVATE tactus_test_support tactus_hand tactus_haptics
                      GTest::gtest_main)
gtest_discover_tests(tactus_hand_tests DISCOVERY_TIMEOUT 60)

# Grasp analysis: force closure and epsilon against analytic cases and a full qhull hull.
add_executable(tactus_grasp_tests
  components/grasp/analysis_test.cpp components/grasp/classifier_test.cpp
  components/grasp/coupling_test.cpp components/grasp/grasp_schedule_test.cpp
  components/grasp/limits_test.cpp components/grasp/hold_rule_test.cpp
  components/grasp/classifier_options_test.cpp
  components/grasp/coupling_options_test.cpp components/grasp/velocity_window_test.cpp
  components/grasp/contact_patch_test.cpp)
target_link_libraries(tactus_grasp_tests PRIVATE tactus_test_support tactus_grasp
                      GTest::gtest_main)
gtest_discover_tests(tactus_grasp_tests DISCOVERY_TIMEOUT 60)

# Every implementation's header tables against its declared ports and parameters.
add_executable(tactus_spec_tests app/specs_test.cpp)
target_link_libraries(tactus_spec_tests PRIVATE tactus_test_support GTest::gtest_main)
gtest_discover_tests(tactus_spec_tests DISCOVERY_TIMEOUT 60)

# The command line end to end: exit codes, files, and documented messages.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_data COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/data_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_devices COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/devices_cli_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_args COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/args_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_grasp COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/grasp_cli_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_overrides COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/overrides_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_measure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/measure_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
# tactus trace export (CSV wide and long, HDF5 read back by h5py) and tactus plot.
add_test(NAME cli_trace_export COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/trace_export_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
# tactus sweep report over hand-written results tables (tests/sweep/data/results_*.csv).
add_test(NAME sweep_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/report_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})

# Sweeps: sweep files, records, results.csv, the manifest, Slurm, reports (tools/sweep/).
add_executable(tactus_sweep_tests sweep/sweep_file_test.cpp sweep/sweep_file_errors_test.cpp
                                 sweep/sweep_validate_test.cpp sweep/results_test.cpp
                                 sweep/slurm_test.cpp sweep/wilson_test.cpp
                                 sweep/report_csv_test.cpp sweep/plot_test.cpp)
target_link_libraries(tactus_sweep_tests PRIVATE tactus_test_support tactus_sweep
                      GTest::gtest_main)
gtest_discover_tests(tactus_sweep_tests DISCOVERY_TIMEOUT 60)
# The command line's libraries (tools/tactus/): the trace tables it shares with the Python module.
add_executable(tactus_cli_tests tactus/trace_table_test.cpp)
target_link_libraries(tactus_cli_tests PRIVATE tactus_test_support tactus_cli GTest::gtest_main)
gtest_discover_tests(tactus_cli_tests DISCOVERY_TIMEOUT 60)
# `tactus sweep` on this machine: rows, results, resume, crashes and timeouts (docs/sweeps.md).
add_test(NAME sweep_local COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/local_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})

# Schedules with devices, in their three variants: simulated, adapters against emulators, replay
# (tests/cli/variants_test.sh), among them the paper's four experiments (schedules/paper/,
# docs/experiments.md). variants_hand, variants_grasp, variants_paper_throw, ...
foreach(schedule hand hand_sim grasp paper/bunny paper/lift paper/throw paper/tray paper/tray_sharp)
  string(REPLACE "/" "_" name "${schedule}")
  add_test(NAME variants_${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
           $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/${schedule}.yaml
           glove:glove tracker:tracker touch:haptic)
endforeach()
# The virtual users' schedules (schedules/users/, docs/users.md): each runs to the end whatever
# the user's outcome (exit 0 or 1, never 2 or 3; tests/models/users/user_schedule_test.sh prints
# it), and in the three device variants (OUTCOME_FREE: each variant exits 0 or 1, the replay as
# the adapter run, with its digest). schedule_users_cube_table, variants_users_cube_table, ...
foreach(schedule cube_table ball bunny tray_carry throw lift)
  add_test(NAME schedule_users_${schedule}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/users/user_schedule_test.sh
           $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/users/${schedule}.yaml)
  add_test(NAME variants_users_${schedule} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
           $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/users/${schedule}.yaml
           glove:glove tracker:tracker touch:haptic)
  set_tests_properties(variants_users_${schedule} PROPERTIES ENVIRONMENT OUTCOME_FREE=1)
endforeach()
# Their twins with the simulation-controlled hand (issue 18, schedules/users/*_sim.yaml), and one
# of them in the three device variants (the replay of a dynamic hand gives the adapter run's digest).
foreach(schedule cube_table ball bunny tray_carry throw lift roll roll_cube)
  add_test(NAME schedule_users_${schedule}_sim
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/users/user_schedule_test.sh
           $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/users/${schedule}_sim.yaml)
endforeach()
add_test(NAME variants_users_cube_table_sim COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/users/cube_table_sim.yaml
         glove:glove tracker:tracker touch:haptic)
set_tests_properties(variants_users_cube_table_sim PROPERTIES ENVIRONMENT OUTCOME_FREE=1)
# A user with nothing in reach says so through an event; the schedule fails an expectation
# (exit 1), it does not crash.
add_test(NAME users_out_of_reach
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/users/user_schedule_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} tests/data/users/out_of_reach.yaml 1
         "expect ok   the user says the cube is out of reach")
# What the paper schedules' expectations cannot say (release velocities, bounces, the tray).
add_executable(tactus_paper_tests paper/paper_schedule_test.cpp)
target_link_libraries(tactus_paper_tests PRIVATE tactus_test_support tactus_grasp GTest::gtest_main)
gtest_discover_tests(tactus_paper_tests DISCOVERY_TIMEOUT 60)

# Golden digests of every schedule for this build profile (schedules/golden/), and the tool.
add_test(NAME golden_digests COMMAND bash ${PROJECT_SOURCE_DIR}/tools/golden.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} ${TACTUS_PROFILE})
add_test(NAME golden_tool COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})

# No wall clock or global randomness in what the simulation runs.
add_test(NAME determinism_lint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/determinism_lint.sh
         ${PROJECT_SOURCE_DIR})

# The examples run as documented.
add_test(NAME example_embed COMMAND tactus_embed ${PROJECT_SOURCE_DIR}/examples/minimal.yaml)
add_test(NAME example_minimal COMMAND tactus run ${PROJECT_SOURCE_DIR}/examples/minimal.yaml --quiet)
# The embedding example runs every schedule of schedules/ and schedules/paper/ with the one
# registry (tools/app/registry.h), expectations passing: embed_demo, embed_paper_lift, ...
file(GLOB embed_schedules RELATIVE ${PROJECT_SOURCE_DIR}/schedules CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/schedules/*.yaml ${PROJECT_SOURCE_DIR}/schedules/paper/*.yaml)
foreach(schedule ${embed_schedules})
  string(REGEX REPLACE "\\.yaml$" "" name "${schedule}")
  string(REPLACE "/" "_" name "${name}")
  add_test(NAME embed_${name} COMMAND tactus_embed ${PROJECT_SOURCE_DIR}/schedules/${schedule})
endforeach()

# Every runnable schedule is a regression test: its expectations must pass.
foreach(schedule demo physics devices)
  add_test(NAME schedule_${schedule}
           COMMAND tactus run ${PROJECT_SOURCE_DIR}/schedules/${schedule}.yaml --quiet)
endforeach()

# The renderer: headless frames (OSMesa), their wiring by --frames, and the command line.
add_executable(tactus_viz_tests viz/egl_test.cpp viz/frames_test.cpp viz/ghost_test.cpp
                                viz/hand_skin_test.cpp viz/orbit_test.cpp viz/wiring_test.cpp)
target_link_libraries(tactus_viz_tests PRIVATE tactus_test_support tactus_cli tactus_viz PNG::PNG
                      GTest::gtest_main)
gtest_discover_tests(tactus_viz_tests DISCOVERY_TIMEOUT 60)
add_test(NAME cli_viz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viz/frames_cli_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_view COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viz/view_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})

# `tactus sweep --backend slurm` on a real single-node Slurm 22.05 the test starts (as root; else
# skipped); the backend's pieces without a cluster are in tactus_sweep_tests (Slurm*).
add_test(NAME sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The installable package (docs/install.md): `cmake --install` with examples/ built out of tree
# against it, and the .deb of `cpack -G DEB` unpacked into a scratch root. Not in the sanitizer
# profile: its libraries need the sanitizers' flags in every program that links them.
if(NOT TACTUS_SANITIZE)
  add_test(NAME install_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
           $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CXX_COMPILER})
  add_test(NAME install_deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh
           $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
endif()
