#pragma once
// An object table laid out by a format read at run time (the release profile takes the release's line
// format from the user's own clone): one line per object, built from literal text and the object's id,
// label and box numbers. The project's own table is spatial_text.h; this one carries no wording itself.
#include "scene/scene.h"

#include <string>
#include <vector>

namespace sg {

struct TableField {
    enum class Kind { Text, Id, Label, Number };
    Kind kind = Kind::Text;
    std::string text;  // Kind::Text
    int box_index = 0; // Kind::Number: 0-2 centre x y z, 3-5 size x y z (an OLT's bbox_3d order)
    int decimals = 2;  // Kind::Number
};

struct TableFormat {
    std::string origin;                      // where the format was read, for errors and config.json
    std::vector<TableField> line;            // one object's line
    std::vector<std::string> skipped_labels; // objects with these labels are left out of the table
    std::string separator = "\n";            // between lines (none after the last)
};

// The lines of the objects in scene order, restricted to only_ids when it is not empty. Labels go in
// as the scene has them, unescaped: the format reproduces another program's text byte for byte.
std::string format_table(const Scene& scene, const TableFormat& format,
                         const std::vector<int>& only_ids = {});

} // namespace sg
