# Images: RGB buffers, PNG codecs, resize, the font and the snapshot comparison.
sg_module(image
  SOURCES
    font.cpp
    image.cpp
    png_encode.cpp
    snapshot.cpp
  PUBLIC util
  EXTERNAL_PRIVATE stb ZLIB::ZLIB
)
