pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
add_library(tactus_physics STATIC anchor.cpp ccd.cpp contact_model.cpp contact_solver.cpp ode_world.cpp
            mesh_hand_contact.cpp ode_world_build.cpp ode_world_checkpoint.cpp ode_world_collide.cpp
            ode_world_contact_joints.cpp ode_world_islands.cpp ode_world_sleep.cpp register.cpp scene.cpp sim_hand.cpp
            sim_hand_ports.cpp spin.cpp substeps.cpp)
# The world's step outside ODE (docs/performance.md, "The simulated-hand throw's real-time
# factor"): -O3 in Release, the same bits with -ffp-contract=off and without fast-math.
set_source_files_properties(anchor.cpp ode_world.cpp ode_world_collide.cpp
                            ode_world_contact_joints.cpp ode_world_islands.cpp ode_world_sleep.cpp
                            PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
target_link_libraries(tactus_physics PUBLIC tactus_kernel tactus_geometry PkgConfig::ODE)

tactus_install_library(tactus_physics physics)
tactus_install_headers()
