# Scenes: points, meshes and the object lookup table; their readers and writers.
sg_module(scene
  SOURCES
    describe.cpp
    load_scene.cpp
    olt.cpp
    olt_over_geometry.cpp
    ply_header.cpp
    ply_reader.cpp
    ply_writer.cpp
    procedural.cpp
    procedural_mesh.cpp
    scannet_reader.cpp
    scene.cpp
    scene_assembly.cpp
    scene_folder.cpp
    scene_limits.cpp
  PUBLIC util
  EXTERNAL_PUBLIC glm::glm
)
