# Datasets, runs over them, scores and reports.
sg_module(eval
  SOURCES
    chart.cpp
    dataset_readers.cpp
    experiments.cpp
    merge.cpp
    metrics.cpp
    prompt_ceiling.cpp
    query.cpp
    record_check.cpp
    release_import.cpp
    report.cpp
    results_log.cpp
    runner.cpp
    scene_source.cpp
  PUBLIC agent image language pipeline scene
  PRIVATE render util
)
