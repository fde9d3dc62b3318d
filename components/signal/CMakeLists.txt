add_library(tactus_signal STATIC filters.cpp math.cpp register.cpp sinks.cpp sources.cpp)
target_link_libraries(tactus_signal PUBLIC tactus_kernel)

tactus_install_library(tactus_signal signal)
tactus_install_headers()
