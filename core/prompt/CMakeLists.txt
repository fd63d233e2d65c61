# Fusion Alignment: visibility, markers and the spatial text.
sg_module(prompt
  SOURCES
    contact_sheet.cpp
    markers.cpp
    spatial_text.cpp
    visibility.cpp
  PUBLIC image scene view
  PRIVATE render util
)
