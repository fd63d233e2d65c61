#include "prompt/table_format.h"

#include <algorithm>
#include <cstdio>

namespace sg {

namespace {
std::string number(float value, int decimals) {
    char buf[64];
    // Printed from the double the float widens to: %.Nf rounds exactly as Python's f"{x:.Nf}" does.
    std::snprintf(buf, sizeof buf, "%.*f", decimals, double(value));
    return buf;
}

float box_value(const Box& box, int index) {
    return index < 3 ? box.center[index] : box.size[index - 3];
}
} // namespace

std::string format_table(const Scene& scene, const TableFormat& format, const std::vector<int>& only_ids) {
    std::string out;
    bool first = true;
    for (const auto& o : scene.objects) {
        if (!only_ids.empty() && std::find(only_ids.begin(), only_ids.end(), o.id) == only_ids.end())
            continue;
        if (std::find(format.skipped_labels.begin(), format.skipped_labels.end(), o.label) !=
            format.skipped_labels.end())
            continue;
        if (!first) out += format.separator;
        first = false;
        for (const auto& f : format.line) {
            switch (f.kind) {
            case TableField::Kind::Text:
                out += f.text;
                break;
            case TableField::Kind::Id:
                out += std::to_string(o.id);
                break;
            case TableField::Kind::Label:
                out += o.label;
                break;
            case TableField::Kind::Number:
                out += number(box_value(o.box, f.box_index), f.decimals);
                break;
            }
        }
    }
    return out;
}

} // namespace sg
