# One query grounded: parse, view, render, markers, choice, every stage in a trace.
sg_module(pipeline
  SOURCES
    grounding_settings.cpp
    option_limits.cpp
    pipeline.cpp
    trace_json.cpp
    view_search.cpp
  PUBLIC agent prompt render scene util view
  PRIVATE language
)
