add_executable(tactus_embed embed.cpp)
target_link_libraries(tactus_embed PRIVATE tactus_app)
set_target_properties(tactus_embed PROPERTIES OUTPUT_NAME tactus-embed
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
