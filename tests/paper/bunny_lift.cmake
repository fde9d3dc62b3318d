# The paper's bunny (figure 2) and virtual lift (section 4.3) experiments, each in its three
# device variants: simulated, the real adapters against emulators, and the replay of their
# journals (tests/cli/variants_test.sh). Included by tests/CMakeLists.txt.
add_test(NAME variants_paper_bunny COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/paper/bunny.yaml
         glove:glove tracker:tracker touch:haptic)
add_test(NAME variants_paper_lift COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/paper/lift.yaml
         glove:glove tracker:tracker touch:haptic)
