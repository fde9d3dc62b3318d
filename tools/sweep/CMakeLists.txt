# gnuplot figures (scripts, data, PNG): the sweep report and `tactus plot`.
add_library(tactus_plot STATIC plot.cpp)
target_link_libraries(tactus_plot PUBLIC tactus_kernel)

# `tactus sweep`: sweep files, rows, results, the local and Slurm backends, reports
# (docs/sweeps.md).
add_library(tactus_sweep STATIC range.cpp sweep_file.cpp sweep_metrics.cpp sweep_rows.cpp
            validate.cpp row.cpp results.cpp sweep_dir.cpp pool.cpp sweep_cli.cpp slurm.cpp
            slurm_queue.cpp report.cpp report_csv.cpp wilson.cpp)
target_link_libraries(tactus_sweep PUBLIC tactus_cli tactus_plot CLI11::CLI11 PkgConfig::XXHASH)

# The version a sweep's manifest records: `git describe` at configure time, else the project's.
execute_process(COMMAND git describe --always --tags --dirty
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE TACTUS_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE git_result ERROR_QUIET)
set(TACTUS_VERSION "${PROJECT_VERSION}")
if(git_result EQUAL 0 AND NOT TACTUS_GIT_DESCRIBE STREQUAL "")
  set(TACTUS_VERSION "${PROJECT_VERSION} (git ${TACTUS_GIT_DESCRIBE})")
endif()
target_compile_definitions(tactus_sweep PRIVATE TACTUS_PROFILE="${TACTUS_PROFILE}"
                           TACTUS_VERSION="${TACTUS_VERSION}")
