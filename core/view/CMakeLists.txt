# Cameras and the static and query-aligned view strategies.
sg_module(view
  SOURCES
    camera.cpp
    strategy.cpp
  PUBLIC scene
  PRIVATE util
)
