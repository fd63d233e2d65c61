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
    release_import.cpp
    replay.cpp
    result_rows.cpp
    report.cpp
    results_log.cpp
    runner.cpp
    scene_lookup.cpp
    scene_source.cpp
  PUBLIC agent image language pipeline scene
  PRIVATE render util
)
