// PLY writer: float x y z, uchar red green blue, int instance, list uchar int vertex_indices, the layout
// the project's scene folders use. The file is built in memory and written atomically.
#include "scene/io.h"
#include "util/error.h"
#include "util/json_file.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>

namespace sg {

namespace {

void check_content(const PlyContent& c, const std::string& file) {
    const size_t n = c.positions.size();
    if (!c.colors.empty() && c.colors.size() != n)
        throw Error(file, "cannot write: " + std::to_string(c.colors.size()) + " colours for " +
                              std::to_string(n) + " vertices");
    if (!c.instance_ids.empty() && c.instance_ids.size() != n)
        throw Error(file, "cannot write: " + std::to_string(c.instance_ids.size()) + " instance ids for " +
                              std::to_string(n) + " vertices");
    for (size_t f = 0; f < c.faces.size(); ++f)
        for (int k = 0; k < 3; ++k)
            if (c.faces[f][k] >= n)
                throw Error(file, "cannot write: face " + std::to_string(f) + " has vertex index " +
                                      std::to_string(c.faces[f][k]) + ", out of range (" + std::to_string(n) +
                                      " vertices)");
}

std::string header_text(const PlyContent& c, PlyEncoding encoding) {
    const char* format = encoding == PlyEncoding::Ascii                ? "ascii"
                         : encoding == PlyEncoding::BinaryLittleEndian ? "binary_little_endian"
                                                                       : "binary_big_endian";
    std::string h = "ply\nformat " + std::string(format) + " 1.0\ncomment written by SeeGround Inspector\n";
    h += "element vertex " + std::to_string(c.positions.size()) + "\n";
    h += "property float x\nproperty float y\nproperty float z\n";
    if (!c.colors.empty()) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (!c.instance_ids.empty()) h += "property int instance\n";
    if (!c.faces.empty())
        h += "element face " + std::to_string(c.faces.size()) + "\nproperty list uchar int vertex_indices\n";
    return h + "end_header\n";
}

template <class T> void append_number(std::string& out, T value, char separator) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value); // shortest exact form
    out.append(buffer, result.ptr);
    out += separator;
}

void append_ascii(std::string& out, const PlyContent& c) {
    for (size_t i = 0; i < c.positions.size(); ++i) {
        const glm::vec3& p = c.positions[i];
        append_number(out, p.x, ' ');
        append_number(out, p.y, ' ');
        append_number(out, p.z, ' ');
        if (!c.colors.empty())
            for (int k = 0; k < 3; ++k)
                append_number(out, static_cast<int>(c.colors[i][k]), ' ');
        if (!c.instance_ids.empty()) append_number(out, c.instance_ids[i], ' ');
        out.back() = '\n';
    }
    for (const auto& f : c.faces) {
        out += "3 ";
        append_number(out, f.x, ' ');
        append_number(out, f.y, ' ');
        append_number(out, f.z, '\n');
    }
}

template <std::endian FileOrder> class BinarySink {
  public:
    explicit BinarySink(char* p) : p_(p) {}
    template <class T> void put(T value) {
        std::memcpy(p_, &value, sizeof value);
        if constexpr (FileOrder != std::endian::native) std::reverse(p_, p_ + sizeof value);
        p_ += sizeof value;
    }

  private:
    char* p_;
};

template <std::endian FileOrder> void append_binary(std::string& out, const PlyContent& c) {
    const size_t stride = 12 + (c.colors.empty() ? 0 : 3) + (c.instance_ids.empty() ? 0 : 4);
    const size_t start = out.size();
    out.resize(start + c.positions.size() * stride + c.faces.size() * 13);
    BinarySink<FileOrder> sink(out.data() + start);
    for (size_t i = 0; i < c.positions.size(); ++i) {
        for (int k = 0; k < 3; ++k)
            sink.put(c.positions[i][k]);
        if (!c.colors.empty())
            for (int k = 0; k < 3; ++k)
                sink.put(c.colors[i][k]);
        if (!c.instance_ids.empty()) sink.put(c.instance_ids[i]);
    }
    for (const auto& f : c.faces) {
        sink.put(uint8_t{3});
        for (int k = 0; k < 3; ++k)
            sink.put(static_cast<int32_t>(f[k]));
    }
}

} // namespace

void write_ply(const fs::path& path, const PlyContent& content, PlyEncoding encoding) {
    check_content(content, path.string());
    std::string out = header_text(content, encoding);
    switch (encoding) {
    case PlyEncoding::Ascii:
        append_ascii(out, content);
        break;
    case PlyEncoding::BinaryLittleEndian:
        append_binary<std::endian::little>(out, content);
        break;
    case PlyEncoding::BinaryBigEndian:
        append_binary<std::endian::big>(out, content);
        break;
    }
    write_text_atomic(path, out);
}

} // namespace sg
