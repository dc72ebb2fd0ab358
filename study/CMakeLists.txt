# whipple::study: nonlinear initial-condition studies: the description (JSON), the runs of a
# grid or a seeded random sample judged by the outcome rules, the recoverable-push boundary
# by bisection, the SQLite database a study lives in and the worker threads that fill it.
# Depends on whipple::simulation and whipple::linear (the critical speeds drawn on the maps).
whipple_add_library(study
  study_records.cpp
  study_description.cpp
  description_rules.cpp
  description_json.cpp
  fate.cpp
  outcome.cpp
  edges_json.cpp
  study_runs.cpp
  study_database.cpp
  runs_csv.cpp
  run_columns.cpp
  study_runner.cpp
  study_status.cpp
  study_figures.cpp
  map_cells.cpp
  worker_pool.cpp
  row_codec.cpp
  study_mpi.cpp
)
target_link_libraries(whipple_study
  PUBLIC whipple::simulation whipple::linear
  PRIVATE SQLite::SQLite3 Threads::Threads $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# MPI (Open MPI, which Debian's SUNDIALS brings along) spreads a study over ranks; without it
# the rest builds and a multi-rank launch is refused.
if(WHIPPLE_MPI)
  target_link_libraries(whipple_study PRIVATE MPI::MPI_CXX)
  target_compile_definitions(whipple_study PRIVATE WHIPPLE_HAVE_MPI)
endif()
# StudyDatabase::Connection derives from a type of the source's anonymous namespace, which GCC
# refuses outside the main file of a translation unit (-Wsubobject-linkage): not in a batch.
set_source_files_properties(study_database.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
