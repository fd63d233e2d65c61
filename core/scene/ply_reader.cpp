// PLY reader: the whole file is read in one go and parsed in memory, so a 200k-point binary scan loads
// in milliseconds. Only vertex and face elements are interpreted; everything else is stepped over.
#include "scene/io.h"
#include "scene/ply_cursor.h"
#include "scene/ply_format.h"
#include "scene/scene_limits.h"
#include "util/error.h"
#include "util/input_file.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace sg {

namespace {

using ply::Element;
using ply::Property;
using ply::Scalar;

// Names real exporters use for a per-vertex instance / object id (ScanNet tools, Open3D, our own writer).
constexpr std::array<std::string_view, 5> kInstanceNames = {"instance", "instance_id", "objectId",
                                                            "object_id", "label_id"};

enum class Role : uint8_t { Skip, X, Y, Z, Red, Green, Blue, Instance };

std::string read_whole_file(const fs::path& path) {
    require_regular_file(path);
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    if (!f) throw Error(path.string(), fs::exists(path) ? "cannot open" : "no such file or directory");
    const auto end = f.tellg();
    // A pipe or a folder has no size (-1), which as a size_t would ask for 16 EB.
    if (end < 0) throw Error(path.string(), "cannot tell its size (not a regular file?)");
    const auto size = static_cast<size_t>(end);
    if (size > kMaxPlyBytes)
        throw Error(path.string(), "is " + std::to_string(size >> 20) + " MiB, over the limit of " +
                                       std::to_string(kMaxPlyBytes >> 20) + " MiB (kMaxPlyBytes)");
    std::string data(size, '\0');
    f.seekg(0);
    if (!f.read(data.data(), static_cast<std::streamsize>(size))) throw Error(path.string(), "read failed");
    return data;
}

// A value as the file wrote it, for messages: "%g" and not a cast to an integer, which would be undefined
// for 1e300 or nan.
std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// Colours arrive as uchar, as float 0..1, or occasionally as 16-bit; all end up as 8-bit.
float color_scale(Scalar type) {
    if (ply::is_float(type)) return 255.0f;
    if (type == Scalar::UInt16) return 1.0f / 257.0f;
    return 1.0f;
}

// Below 0 means "no object" (-1 by convention); otherwise the id must be a whole number that fits an
// int: 2^40 + 100 is refused, not truncated to 100, and NaN is not quietly "no object".
template <class Cursor> int32_t to_instance(Cursor& c, double value, size_t vertex) {
    if (value < 0.0 && value >= INT32_MIN && value == std::floor(value)) return -1;
    if (!(value >= 0.0 && value <= INT32_MAX) || value != std::floor(value))
        c.fail("vertex " + std::to_string(vertex) + " has instance id " + number_text(value) +
               ", not a whole number from 0 to 2147483647 (or negative for no object)");
    return static_cast<int32_t>(value);
}

uint8_t to_color(double value, float scale) {
    const double v = std::round(value * scale);
    return static_cast<uint8_t>(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 255.0));
}

struct VertexLayout {
    std::vector<Role> roles;
    std::array<float, 3> color_scale{1.0f, 1.0f, 1.0f};
    bool has_color = false;
    bool has_instance = false;
};

VertexLayout vertex_layout(const Element& e, const std::string& file) {
    VertexLayout layout;
    layout.roles.assign(e.properties.size(), Role::Skip);
    auto assign = [&](std::string_view name, Role role) {
        const int i = e.find(name);
        if (i < 0 || e.properties[i].is_list) return -1;
        layout.roles[i] = role;
        return i;
    };
    const std::array<std::pair<const char*, Role>, 3> axes = {
        {{"x", Role::X}, {"y", Role::Y}, {"z", Role::Z}}};
    for (const auto& [axis, role] : axes)
        if (assign(axis, role) < 0)
            throw Error(file, "line " + std::to_string(e.line) + ": element 'vertex' has no property '" +
                                  axis + "' (x, y and z are required)");
    struct Channel {
        const char* name;
        const char* alias; // the spelling of some exporters (e.g. Meshlab)
        Role role;
    };
    const std::array<Channel, 3> channels = {{{"red", "diffuse_red", Role::Red},
                                              {"green", "diffuse_green", Role::Green},
                                              {"blue", "diffuse_blue", Role::Blue}}};
    std::array<int, 3> channel{-1, -1, -1};
    for (int c = 0; c < 3; ++c) {
        channel[c] = assign(channels[c].name, channels[c].role);
        if (channel[c] < 0) channel[c] = assign(channels[c].alias, channels[c].role);
    }
    layout.has_color = channel[0] >= 0 && channel[1] >= 0 && channel[2] >= 0;
    if (!layout.has_color)
        for (int c : channel)
            if (c >= 0) layout.roles[c] = Role::Skip; // a lone channel is not a colour
    for (int c = 0; c < 3 && layout.has_color; ++c)
        layout.color_scale[c] = color_scale(e.properties[channel[c]].type);
    for (auto name : kInstanceNames)
        if (!layout.has_instance) layout.has_instance = assign(name, Role::Instance) >= 0;
    return layout;
}

// Counts arrive as doubles, and in ASCII they can be anything ("-1", "2.5", "1e300", "nan"); casting
// those to size_t is undefined behaviour (found by fuzzing), so only whole numbers a uint32 count could
// hold pass.
template <class Cursor> size_t list_length(Cursor& c, const Property& p) {
    const double n = c.read(p.count_type);
    if (!(n >= 0.0 && n <= 4294967295.0) || n != std::floor(n))
        c.fail("invalid list length " + std::to_string(n) + " in property '" + p.name + "'");
    return static_cast<size_t>(n);
}

template <class Cursor> void skip_list(Cursor& c, const Property& p) {
    c.skip_items(p.type, list_length(c, p));
}

template <class Cursor>
void read_vertices(Cursor& c, const Element& e, const std::string& file, PlyContent& out) {
    const VertexLayout layout = vertex_layout(e, file);
    const size_t hint = c.capacity_hint(e);
    out.positions.reserve(hint);
    if (layout.has_color) out.colors.reserve(hint);
    if (layout.has_instance) out.instance_ids.reserve(hint);
    for (size_t i = 0; i < e.count; ++i) {
        c.begin_record(e, i);
        std::array<double, 3> xyz{0.0, 0.0, 0.0};
        std::array<double, 3> rgb{0.0, 0.0, 0.0};
        double instance = -1.0;
        for (size_t k = 0; k < e.properties.size(); ++k) {
            const Property& prop = e.properties[k];
            if (prop.is_list) {
                skip_list(c, prop);
                continue;
            }
            switch (layout.roles[k]) {
            case Role::Skip:
                c.skip_items(prop.type, 1);
                break;
            case Role::X:
                xyz[0] = c.read(prop.type);
                break;
            case Role::Y:
                xyz[1] = c.read(prop.type);
                break;
            case Role::Z:
                xyz[2] = c.read(prop.type);
                break;
            case Role::Red:
                rgb[0] = c.read(prop.type);
                break;
            case Role::Green:
                rgb[1] = c.read(prop.type);
                break;
            case Role::Blue:
                rgb[2] = c.read(prop.type);
                break;
            case Role::Instance:
                instance = c.read(prop.type);
                break;
            }
        }
        // A coordinate is read as a double: a float cast of 1e39 would already be infinite.
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
            c.fail("vertex " + std::to_string(i) + " has a non-finite coordinate (" + number_text(xyz[0]) +
                   ", " + number_text(xyz[1]) + ", " + number_text(xyz[2]) + ")");
        for (int a = 0; a < 3; ++a)
            if (std::abs(xyz[a]) > kMaxCoordinateM)
                c.fail("vertex " + std::to_string(i) + " has coordinate " + number_text(xyz[a]) +
                       ", beyond the limit of " + number_text(kMaxCoordinateM) + " metres (kMaxCoordinateM)");
        const glm::vec3 p(static_cast<float>(xyz[0]), static_cast<float>(xyz[1]), static_cast<float>(xyz[2]));
        out.positions.push_back(p);
        if (layout.has_color)
            out.colors.emplace_back(to_color(rgb[0], layout.color_scale[0]),
                                    to_color(rgb[1], layout.color_scale[1]),
                                    to_color(rgb[2], layout.color_scale[2]));
        if (layout.has_instance) out.instance_ids.push_back(to_instance(c, instance, i));
    }
}

// How many triangles the faces fan out to, so the vector is allocated once: grown by doubling, its last
// copy held 1.5 times the triangles (a 102 MB file of 255-sided faces peaked at 604 MB). A first pass
// reads only the list lengths; in text the other tokens are stepped over unparsed, which costs less than
// the copies it saves.
template <class Cursor> size_t triangle_count(Cursor c, const Element& e, int index_property) {
    size_t triangles = 0;
    for (size_t f = 0; f < e.count; ++f) {
        c.begin_record(e, f);
        for (size_t k = 0; k < e.properties.size(); ++k) {
            const Property& prop = e.properties[k];
            if (!prop.is_list) {
                c.skip_items(prop.type, 1);
                continue;
            }
            const size_t n = list_length(c, prop);
            if (static_cast<int>(k) == index_property && n >= 3) triangles += n - 2;
            c.skip_items(prop.type, n);
        }
    }
    return triangles;
}

template <class Cursor>
void read_faces(Cursor& c, const Element& e, size_t vertex_count, const std::string& file, PlyContent& out) {
    int index_property = e.find("vertex_indices");
    if (index_property < 0) index_property = e.find("vertex_index");
    if (index_property < 0 || !e.properties[index_property].is_list)
        throw Error(file, "line " + std::to_string(e.line) +
                              ": element 'face' has no 'vertex_indices' (or 'vertex_index') list");
    out.faces.reserve(triangle_count(c, e, index_property));
    std::vector<uint32_t> polygon;
    for (size_t f = 0; f < e.count; ++f) {
        c.begin_record(e, f);
        for (size_t k = 0; k < e.properties.size(); ++k) {
            const Property& prop = e.properties[k];
            if (static_cast<int>(k) != index_property) {
                prop.is_list ? skip_list(c, prop) : c.skip_items(prop.type, 1);
                continue;
            }
            const size_t n = list_length(c, prop);
            polygon.clear();
            for (size_t v = 0; v < n; ++v) {
                const double index = c.read(prop.type);
                // Written so that NaN fails too: it compares false both ways.
                if (!(index >= 0.0 && index < static_cast<double>(vertex_count)))
                    c.fail("face " + std::to_string(f) + " has vertex index " + number_text(index) +
                           ", out of range (the file has " + std::to_string(vertex_count) + " vertices)");
                polygon.push_back(static_cast<uint32_t>(index));
            }
        }
        for (size_t v = 1; v + 1 < polygon.size(); ++v)
            out.faces.emplace_back(polygon[0], polygon[v], polygon[v + 1]);
    }
}

template <class Cursor> void skip_element(Cursor& c, const Element& e) {
    if (c.skip_element(e)) return;
    for (size_t i = 0; i < e.count; ++i) {
        c.begin_record(e, i);
        for (const auto& prop : e.properties)
            prop.is_list ? skip_list(c, prop) : c.skip_items(prop.type, 1);
    }
}

template <class Cursor> PlyContent read_body(Cursor c, const ply::Header& header, const std::string& file) {
    const auto vertex = std::find_if(header.elements.begin(), header.elements.end(),
                                     [](const Element& e) { return e.name == "vertex"; });
    if (vertex == header.elements.end()) throw Error(file, "the header declares no 'vertex' element");
    PlyContent out;
    for (const auto& e : header.elements) {
        if (e.name == "vertex")
            read_vertices(c, e, file, out);
        else if (e.name == "face")
            read_faces(c, e, vertex->count, file, out);
        else
            skip_element(c, e);
    }
    return out; // bytes after the last element are ignored, as other readers do
}

} // namespace

PlyContent read_ply(const fs::path& path) {
    return read_ply_bytes(read_whole_file(path), path.string());
}

PlyContent read_ply_bytes(std::string_view data, const std::string& file) {
    const ply::Header header = ply::parse_header(data, file);
    switch (header.encoding) {
    case PlyEncoding::Ascii:
        return read_body(ply::AsciiCursor(data, header.body_offset, header.body_line, file), header, file);
    case PlyEncoding::BinaryLittleEndian:
        return read_body(ply::BinaryCursor<std::endian::little>(data, header.body_offset, file), header,
                         file);
    case PlyEncoding::BinaryBigEndian:
        return read_body(ply::BinaryCursor<std::endian::big>(data, header.body_offset, file), header, file);
    }
    throw Error(file, "unknown PLY encoding");
}

} // namespace sg
