# Virtual users (issue 17): the population of users and their draw (population.cpp); the
# user.task component and its reach, grip and task rules are added here by their owner.
add_library(tactus_users STATIC population.cpp)
target_link_libraries(tactus_users PUBLIC tactus_kernel)

# The task-driven user (user.task): reach, grip, task lines, the component and its registration.
target_sources(tactus_users PRIVATE reach.cpp grip.cpp grip_site.cpp pinch.cpp roll.cpp throw.cpp tasks.cpp
                                    task_user.cpp
                                    register.cpp)
target_link_libraries(tactus_users PUBLIC tactus_hand tactus_grasp tactus_physics
                      tactus_device_models)

tactus_install_library(tactus_users users)
tactus_install_headers()
