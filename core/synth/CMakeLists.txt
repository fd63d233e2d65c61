# Synthetic rooms from the CC-0 furniture models, with their queries.
sg_module(synth
  SOURCES
    catalog.cpp
    classify.cpp
    color_name.cpp
    compose.cpp
    layout.cpp
    model.cpp
    obj_mtl.cpp
    piece_source.cpp
    properties.cpp
    queries.cpp
    query_relations.cpp
    query_viewpoint.cpp
    room_plans.cpp
    shell.cpp
    surface.cpp
    texture.cpp
    zip_reader.cpp
  PUBLIC scene
  PRIVATE util
  EXTERNAL_PRIVATE stb ZLIB::ZLIB
)
