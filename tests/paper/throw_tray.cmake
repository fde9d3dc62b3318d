# The paper's ballistic-motion and spring-damper experiments (schedules/paper/throw.yaml,
# tray.yaml, tray_sharp.yaml), each in its three device variants: simulated, adapters against
# emulators, replay. Their checks beyond `expect:` are in paper_schedule_test.cpp.
add_test(NAME variants_paper_throw COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/paper/throw.yaml
         glove:glove tracker:tracker touch:haptic)
add_test(NAME variants_paper_tray COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/paper/tray.yaml
         glove:glove tracker:tracker touch:haptic)
add_test(NAME variants_paper_tray_sharp COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_test.sh
         $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR} schedules/paper/tray_sharp.yaml
         glove:glove tracker:tracker touch:haptic)
