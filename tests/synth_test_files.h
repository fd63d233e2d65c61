#pragma once
// Small furniture libraries written by the tests themselves, so the synth tests need no package.
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace synth_test {

inline void put16(std::vector<uint8_t>& v, uint32_t x) {
    v.push_back(uint8_t(x));
    v.push_back(uint8_t(x >> 8));
}
inline void put32(std::vector<uint8_t>& v, uint32_t x) {
    put16(v, x & 0xFFFF);
    put16(v, x >> 16);
}

// A ZIP archive with the given entries, deflated (raw) or stored.
inline std::vector<uint8_t> make_zip(const std::vector<std::pair<std::string, std::string>>& files,
                                     bool compress) {
    std::vector<uint8_t> out, dir;
    for (const auto& [name, content] : files) {
        std::vector<uint8_t> data(content.begin(), content.end());
        const uint32_t crc = uint32_t(crc32(0L, data.data(), uInt(data.size())));
        if (compress) {
            z_stream s{};
            deflateInit2(&s, 9, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
            std::vector<uint8_t> z(deflateBound(&s, uLong(data.size())) + 16);
            s.next_in = data.data();
            s.avail_in = uInt(data.size());
            s.next_out = z.data();
            s.avail_out = uInt(z.size());
            ::deflate(&s, Z_FINISH);
            z.resize(s.total_out);
            deflateEnd(&s);
            data = z;
        }
        const uint32_t offset = uint32_t(out.size());
        put32(out, 0x04034b50);
        put16(out, 20), put16(out, 0), put16(out, compress ? 8 : 0), put16(out, 0), put16(out, 0);
        put32(out, crc), put32(out, uint32_t(data.size())), put32(out, uint32_t(content.size()));
        put16(out, uint16_t(name.size())), put16(out, 0);
        out.insert(out.end(), name.begin(), name.end());
        out.insert(out.end(), data.begin(), data.end());
        put32(dir, 0x02014b50);
        put16(dir, 20), put16(dir, 20), put16(dir, 0), put16(dir, compress ? 8 : 0), put16(dir, 0),
            put16(dir, 0);
        put32(dir, crc), put32(dir, uint32_t(data.size())), put32(dir, uint32_t(content.size()));
        put16(dir, uint16_t(name.size())), put16(dir, 0), put16(dir, 0), put16(dir, 0), put16(dir, 0);
        put32(dir, 0), put32(dir, offset);
        dir.insert(dir.end(), name.begin(), name.end());
    }
    const uint32_t dir_offset = uint32_t(out.size());
    out.insert(out.end(), dir.begin(), dir.end());
    put32(out, 0x06054b50);
    put16(out, 0), put16(out, 0), put16(out, uint16_t(files.size())), put16(out, uint16_t(files.size()));
    put32(out, uint32_t(dir.size())), put32(out, dir_offset), put16(out, 0);
    return out;
}

inline void write_bytes(const std::filesystem::path& p, const std::vector<uint8_t>& bytes) {
    std::filesystem::create_directories(p.parent_path());
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// A unit box OBJ (Y up, front +z) with texture coordinates, one material.
inline std::string box_obj(const std::string& mtl, const std::string& material) {
    return "mtllib " + mtl +
           "\n"
           "v -1 0 -1\nv 1 0 -1\nv 1 2 -1\nv -1 2 -1\nv -1 0 1\nv 1 0 1\nv 1 2 1\nv -1 2 1\n"
           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
           "usemtl " +
           material +
           "\n"
           "f 1/1 2/2 3/3 4/4\nf 5/1 6/2 7/3 8/4\nf 1/1 5/2 8/3 4/4\nf 2/1 6/2 7/3 3/4\nf 4/1 3/2 7/3 8/4\nf "
           "-8/1 -7/2 -3/3 -4/4\n";
}

// A 2x2 binary PPM: red, green / blue, white (stb_image reads PNM).
inline std::string tiny_ppm() {
    std::string s = "P6\n2 2\n255\n";
    const unsigned char px[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    s.append(reinterpret_cast<const char*>(px), sizeof px);
    return s;
}

struct TinyEntry {
    std::string name, category;
    float w, d, h;
    float elevation = 0;
    bool door_or_window = false;
};

// A furniture library with enough classes for a bedroom; entry "Broken chair" has a bad OBJ index.
inline std::filesystem::path write_tiny_library(const std::filesystem::path& dir) {
    const std::vector<TinyEntry> entries = {
        {"Bed", "Bedroom", 140, 200, 60},
        {"Bedside table", "Bedroom", 45, 40, 50},
        {"Desk lamp", "Lights", 20, 20, 35},
        {"Wardrobe", "Bedroom", 100, 60, 200},
        {"Desk", "Office", 120, 60, 72},
        {"Chair", "Living room", 45, 50, 85},
        {"Broken chair", "Living room", 45, 50, 85},
        {"Plant", "Living room", 40, 40, 80},
        {"Dustbin", "Office", 25, 25, 35},
        {"Cupboard", "Bedroom", 80, 40, 120},
        {"Bookcase", "Living room", 80, 35, 150},
        {"Shelves", "Living room", 79, 39, 79},
        {"Radiator", "Miscellaneous", 80, 10, 50},
        {"Armchair", "Living room", 80, 80, 80},
        {"Window", "Doors and windows", 100, 20, 120, 0, true},
    };
    std::vector<std::pair<std::string, std::string>> files;
    std::string props =
        "# tiny test catalog\nid=Tiny\nname=Tiny test library\nversion=1.0\nlicense=Public domain\n";
    for (size_t i = 0; i < entries.size(); ++i) {
        const auto& e = entries[i];
        const std::string n = std::to_string(i + 1), folder = "tiny/m" + n + "/";
        props += "id#" + n + "=Tiny#m" + n + "\nname#" + n + "=" + e.name + "\ncategory#" + n + "=" +
                 e.category + "\nwidth#" + n + "=" + std::to_string(e.w) + "\ndepth#" + n + "=" +
                 std::to_string(e.d) + "\nheight#" + n + "=" + std::to_string(e.h) + "\nmodel#" + n + "=/" +
                 folder + "m.obj\ncreator#" + n + "=Test\ndoorOrWindow#" + n +
                 (e.door_or_window ? "=true\n" : "=false\n");
        const bool textured = i % 3 == 0;
        std::string obj = box_obj("m.mtl", "mat");
        if (e.name == "Broken chair") obj += "f 1 2 99\n";
        files.push_back({folder + "m.obj", obj});
        const float shade = 0.2f + 0.05f * float(i);
        files.push_back({folder + "m.mtl", "newmtl mat\nKd " + std::to_string(shade) + " 0.4 0.6\nd 1\n" +
                                               std::string(textured ? "map_Kd tex.ppm\n" : "")});
        if (textured) files.push_back({folder + "tex.ppm", tiny_ppm()});
    }
    files.insert(files.begin(), {"PluginFurnitureCatalog.properties", props});
    const auto path = dir / "tiny.sh3f";
    write_bytes(path, make_zip(files, true));
    return path;
}

} // namespace synth_test
