# Fusion Alignment: visibility, markers and the spatial text.
sg_module(prompt
  SOURCES
    box_top_markers.cpp
    contact_sheet.cpp
    markers.cpp
    spatial_text.cpp
    table_format.cpp
    utterance_text.cpp
    visibility.cpp
  PUBLIC image scene view
  PRIVATE render util
)
