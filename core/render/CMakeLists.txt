# Renderers by name: the CPU rasteriser and GL (OSMesa) behind one interface.
sg_module(render
  SOURCES
    box_geometry.cpp
    box_layout.cpp
    cpu_lines.cpp
    cpu_points.cpp
    cpu_raster.cpp
    cpu_renderer.cpp
    cpu_target.cpp
    cpu_triangles.cpp
    frame_buffers.cpp
    gl_program.cpp
    gl_renderer.cpp
    gl_table.cpp
    make_renderer.cpp
    osmesa_context.cpp
    render_options.cpp
    ${SG_EMBEDDED_SHADERS}
  PUBLIC image scene util view
  EXTERNAL_PRIVATE ${CMAKE_DL_LIBS}
)
