#pragma once
// TrueType text onto images (marker labels, contact-sheet captions). DejaVu Sans Bold from Debian's
// fonts-dejavu-core by default; SG_FONT overrides the path.
#include "image/image.h"

#include <memory>
#include <string>
#include <vector>

namespace sg {

class Font {
  public:
    static const Font& default_font(); // loaded once; throws sg::Error naming the path when missing
    explicit Font(const std::string& ttf_path);
    ~Font();

    // Width and height in pixels of `text` at `px` pixel height.
    [[nodiscard]] std::pair<int, int> measure(const std::string& text, float px) const;
    // Draws with (x, y) the top-left corner of the text box; alpha-blended, clipped to the image.
    void draw(ImageRgb& image, int x, int y, const std::string& text, float px,
              const unsigned char color[3]) const;

  private:
    std::vector<unsigned char> ttf_;
    struct Info;
    std::unique_ptr<Info> info_;
};

} // namespace sg
