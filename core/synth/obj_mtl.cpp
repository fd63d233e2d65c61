#include "synth/obj_mtl.h"

#include "util/error.h"

#include <charconv>
#include <map>
#include <string_view>

namespace sg::synth {

namespace {
bool blank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

// Splits a line into whitespace-separated tokens without allocating.
std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && blank(line[i]))
            ++i;
        const size_t start = i;
        while (i < line.size() && !blank(line[i]))
            ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// The text after the keyword, trimmed: file names may contain spaces.
std::string rest_of_line(std::string_view line, std::string_view keyword) {
    std::string_view r = line.substr(line.find(keyword) + keyword.size());
    while (!r.empty() && blank(r.front()))
        r.remove_prefix(1);
    while (!r.empty() && blank(r.back()))
        r.remove_suffix(1);
    return std::string(r);
}

float to_float(std::string_view t, const std::string& ctx) {
    float v = 0.0f;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
        throw Error(ctx, "bad number '" + std::string(t) + "'");
    return v;
}

long to_long(std::string_view t, const std::string& ctx) {
    long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || v == 0)
        throw Error(ctx, "bad index '" + std::string(t) + "'");
    return v;
}

// OBJ indices are 1-based; negative ones count back from the latest element.
int32_t resolve(long idx, size_t count, const std::string& ctx) {
    const long r = idx > 0 ? idx - 1 : long(count) + idx;
    if (r < 0 || r >= long(count)) throw Error(ctx, "index " + std::to_string(idx) + " out of range");
    return int32_t(r);
}

// Iterates the logical lines of an OBJ/MTL text (a trailing backslash continues a line).
template <class F> void for_each_line(const std::string& text, F&& f) {
    size_t pos = 0, line_no = 0;
    std::string joined;
    while (pos < text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + pos, end - pos);
        ++line_no;
        pos = end + 1;
        while (!line.empty() && blank(line.back()))
            line.remove_suffix(1);
        if (!line.empty() && line.back() == '\\') {
            joined.append(line.substr(0, line.size() - 1));
            joined += ' ';
            continue;
        }
        if (!joined.empty()) {
            joined.append(line);
            f(std::string_view(joined), line_no);
            joined.clear();
        } else {
            f(line, line_no);
        }
    }
    if (!joined.empty()) f(std::string_view(joined), line_no);
}
} // namespace

ObjData parse_obj(const std::string& text, const std::string& name) {
    ObjData obj;
    std::map<std::string, int32_t> material_index;
    std::map<std::string, int32_t> group_index{{"default", 0}};
    int32_t material = -1, group = 0;
    std::vector<std::array<int32_t, 2>> poly;
    for_each_line(text, [&](std::string_view line, size_t line_no) {
        const auto t = tokens(line);
        if (t.empty() || t[0][0] == '#') return;
        const std::string ctx = name + ":" + std::to_string(line_no);
        const std::string_view k = t[0];
        if (k == "v") {
            if (t.size() < 4) throw Error(ctx, "vertex needs x y z");
            obj.positions.emplace_back(to_float(t[1], ctx), to_float(t[2], ctx), to_float(t[3], ctx));
        } else if (k == "vt") {
            if (t.size() < 2) throw Error(ctx, "texture coordinate needs u [v]");
            obj.uvs.emplace_back(to_float(t[1], ctx), t.size() > 2 ? to_float(t[2], ctx) : 0.0f);
        } else if (k == "vn") {
            if (t.size() < 4) throw Error(ctx, "normal needs x y z");
            ++obj.normal_count;
        } else if (k == "f") {
            poly.clear();
            for (size_t i = 1; i < t.size(); ++i) {
                const std::string_view c = t[i];
                const size_t s1 = c.find('/');
                const int32_t v = resolve(to_long(c.substr(0, s1), ctx), obj.positions.size(), ctx);
                int32_t vt = -1;
                if (s1 != std::string_view::npos) {
                    const size_t s2 = c.find('/', s1 + 1);
                    const auto vt_text =
                        c.substr(s1 + 1, s2 == std::string_view::npos ? c.npos : s2 - s1 - 1);
                    if (!vt_text.empty()) vt = resolve(to_long(vt_text, ctx), obj.uvs.size(), ctx);
                    if (s2 != std::string_view::npos && s2 + 1 < c.size())
                        resolve(to_long(c.substr(s2 + 1), ctx), obj.normal_count, ctx);
                }
                poly.push_back({v, vt});
            }
            // Fan triangulation (furniture polygons are convex in practice); a face of fewer than three
            // corners is degenerate: exporters write them and Sweet Home 3D ignores them, so do we.
            for (size_t i = 1; i + 1 < poly.size(); ++i) {
                ObjTriangle tri;
                const std::array<size_t, 3> c{0, i, i + 1};
                for (int j = 0; j < 3; ++j) {
                    tri.v[j] = uint32_t(poly[c[j]][0]);
                    tri.vt[j] = poly[c[j]][1];
                }
                tri.material = material;
                tri.group = group;
                obj.triangles.push_back(tri);
            }
        } else if (k == "usemtl") {
            const std::string m = rest_of_line(line, "usemtl");
            auto [it, added] = material_index.emplace(m, int32_t(obj.material_names.size()));
            if (added) obj.material_names.push_back(m);
            material = it->second;
        } else if (k == "mtllib") {
            obj.mtllibs.push_back(rest_of_line(line, "mtllib"));
        } else if (k == "g" || k == "o") {
            const std::string g = t.size() > 1 ? rest_of_line(line, k) : "default";
            auto [it, added] = group_index.emplace(g, int32_t(obj.groups.size()));
            if (added) obj.groups.push_back(g);
            group = it->second;
        }
        // s, l, p, vp and the rest carry nothing we sample.
    });
    if (obj.triangles.empty()) throw Error(name, "no faces");
    return obj;
}

std::vector<MtlMaterial> parse_mtl(const std::string& text, const std::string& name) {
    std::vector<MtlMaterial> out;
    for_each_line(text, [&](std::string_view line, size_t line_no) {
        const auto t = tokens(line);
        if (t.empty() || t[0][0] == '#') return;
        const std::string ctx = name + ":" + std::to_string(line_no);
        const std::string_view k = t[0];
        if (k == "newmtl") {
            out.push_back({});
            out.back().name = rest_of_line(line, "newmtl");
            return;
        }
        if (out.empty()) {
            if (k == "Kd" || k == "d" || k == "Tr" || k == "map_Kd")
                throw Error(ctx, "'" + std::string(k) + "' before newmtl");
            return;
        }
        MtlMaterial& m = out.back();
        if (k == "Kd") {
            if (t.size() < 4) {
                if (t.size() == 2 && t[1] != "spectral" && t[1] != "xyz") {
                    const float g = to_float(t[1], ctx);
                    m.kd = glm::vec3(g);
                    return;
                }
                throw Error(ctx, "Kd needs r g b");
            }
            m.kd = glm::clamp(glm::vec3(to_float(t[1], ctx), to_float(t[2], ctx), to_float(t[3], ctx)), 0.0f,
                              1.0f);
        } else if (k == "d" && t.size() > 1) {
            m.opacity = glm::clamp(to_float(t.back(), ctx), 0.0f, 1.0f);
        } else if (k == "Tr" && t.size() > 1) {
            m.opacity = 1.0f - glm::clamp(to_float(t.back(), ctx), 0.0f, 1.0f);
        } else if (k == "map_Kd") {
            // Skip options (-s u v w, -clamp on, ...): what is left is the file name.
            size_t i = 1;
            while (i < t.size() && t[i][0] == '-' && t[i].size() > 1) {
                ++i;
                while (i < t.size() && t[i][0] != '-' && i + 1 < t.size()) {
                    float dummy;
                    const auto r = std::from_chars(t[i].data(), t[i].data() + t[i].size(), dummy);
                    if (r.ec != std::errc() && t[i] != "on" && t[i] != "off") break;
                    ++i;
                }
            }
            if (i >= t.size()) throw Error(ctx, "map_Kd without a file name");
            const size_t at = size_t(t[i].data() - line.data());
            std::string file(line.substr(at));
            while (!file.empty() && blank(file.back()))
                file.pop_back();
            m.map_kd = file;
        }
    });
    return out;
}

} // namespace sg::synth
