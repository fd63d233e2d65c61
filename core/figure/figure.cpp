#include "figure/figure.h"

#include "figure/figure_canvas.h"
#include "figure/figure_views.h"
#include "util/error.h"
#include "view/overlay_geometry.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>

namespace sg {

using figure::Canvas;
using figure::RenderedView;
using figure::TextStyle;

namespace {
// Print colours: darker than the inspector's, which are made for a dark screen.
namespace ink {
constexpr Rgb8 text{25, 25, 25}, muted{100, 100, 100}, correct{20, 150, 60}, wrong{215, 35, 35},
    truth{150, 50, 230}, candidate{240, 140, 10}, anchor{30, 110, 230}, camera{110, 110, 110},
    legend_frame{200, 200, 200};
}

struct Metrics {
    int margin = 0, gap = 0, inner_gap = 0;
    TextStyle caption, caption_italic, title;
    double line_h = 0, title_line_h = 0, outline = 0, thin = 0;
};

Metrics metrics(const FigureOptions& o, int width) {
    Metrics m;
    const double pt = o.dpi / 72.0;
    m.gap = std::max(2, int(std::lround(6.0 * pt)));
    m.inner_gap = std::max(1, int(std::lround(2.0 * pt)));
    m.margin = std::max(1, int(std::lround(2.0 * pt)));
    // A figure a few hundred pixels wide still gets text a reader can see.
    const double min_px = std::max(9.0, width / 120.0);
    m.caption.px = std::max(min_px, o.caption_pt * pt);
    m.caption_italic = m.caption;
    m.caption_italic.italic = true;
    m.title.px = std::max(min_px, o.title_pt * pt);
    m.title.bold = true;
    m.line_h = 1.25 * m.caption.px;
    m.title_line_h = 1.25 * m.title.px;
    m.outline = std::max(2.0, 1.0 * pt);
    m.thin = std::max(1.0, 0.5 * pt);
    return m;
}

std::optional<bool> correctness(const FigureCase& c) {
    if (!c.truth_id) return std::nullopt;
    return c.trace->predicted_id && *c.trace->predicted_id == *c.truth_id;
}

Rgb8 answer_ink(const FigureCase& c) {
    const auto ok = correctness(c);
    return ok && !*ok ? ink::wrong : ink::correct;
}

std::string object_text(const Scene& s, int id) {
    const Object* o = s.find(id);
    return std::to_string(id) + " " + (o ? o->label : std::string("(not in the scene)"));
}

size_t utf8_step(const std::string& s, size_t i) {
    ++i;
    while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80)
        ++i;
    return i;
}

// Greedy word wrap; a word wider than the line is cut between characters.
std::vector<std::string> wrap(const std::string& text, const TextStyle& style, double width) {
    std::vector<std::string> lines;
    std::string line;
    auto fits = [&](const std::string& s) { return figure::text_width(s, style) <= width; };
    size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
            ++i;
        size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])))
            ++j;
        if (j == i) break;
        std::string word = text.substr(i, j - i);
        i = j;
        const std::string joined = line.empty() ? word : line + " " + word;
        if (fits(joined)) {
            line = joined;
            continue;
        }
        if (!line.empty()) lines.push_back(line);
        line.clear();
        while (!fits(word)) { // cut the longest head that fits (at least one character)
            size_t cut = utf8_step(word, 0);
            for (size_t k = utf8_step(word, 0); k < word.size(); k = utf8_step(word, k)) {
                if (!fits(word.substr(0, k))) break;
                cut = k;
            }
            lines.push_back(word.substr(0, cut));
            word = word.substr(cut);
        }
        line = word;
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

struct TextLine {
    std::string text;
    TextStyle style;
    Rgb8 color;
    double height;
};

void add_wrapped(std::vector<TextLine>& out, const std::string& text, const TextStyle& style, Rgb8 color,
                 double line_h, double width) {
    for (auto& l : wrap(text, style, width))
        out.push_back({std::move(l), style, color, line_h});
}

std::vector<TextLine> caption_lines(const FigureCase& c, bool utterance, double width, const Metrics& m) {
    std::vector<TextLine> out;
    const GroundingTrace& t = *c.trace;
    if (!c.title.empty()) add_wrapped(out, c.title, m.title, ink::text, m.title_line_h, width);
    if (utterance)
        add_wrapped(out, "\u201c" + t.query.utterance + "\u201d", m.caption_italic, ink::text, m.line_h,
                    width);
    const auto ok = correctness(c);
    if (t.predicted_id) {
        const std::string verdict = !ok ? "" : *ok ? "  \u2713 correct" : "  \u2717 wrong";
        add_wrapped(out, "answer: " + object_text(*c.scene, *t.predicted_id) + verdict, m.caption,
                    answer_ink(c), m.line_h, width);
    } else {
        add_wrapped(out, "no answer" + (t.error.empty() ? std::string() : ": " + t.error), m.caption,
                    ink::wrong, m.line_h, width);
    }
    if (c.truth_id)
        add_wrapped(out, "truth: " + object_text(*c.scene, *c.truth_id), m.caption,
                    ok && *ok ? ink::muted : ink::truth, m.line_h, width);
    return out;
}

double lines_height(const std::vector<TextLine>& lines) {
    double h = 0;
    for (const auto& l : lines)
        h += l.height;
    return h;
}

void draw_lines(Canvas& canvas, const std::vector<TextLine>& lines, double x, double y) {
    for (const auto& l : lines) {
        canvas.text(x, y + 0.8 * l.height, l.text, l.style, l.color); // ascent ~ 0.93 em of a 1.25 em line
        y += l.height;
    }
}

void draw_box(Canvas& canvas, const Camera& cam, const Box& box, glm::vec2 origin, Rgb8 color, double width) {
    const glm::vec2 hi(float(cam.width), float(cam.height));
    for (Segment2 s : box_outline(cam, box))
        if (clip_to_rect(s, {0.0f, 0.0f}, hi)) canvas.line(origin + s.a, origin + s.b, color, width);
}

ImageRgb crop(const ImageRgb& img, int x0, int y0, int x1, int y1) {
    x0 = std::clamp(x0, 0, img.width);
    x1 = std::clamp(x1, 0, img.width);
    y0 = std::clamp(y0, 0, img.height);
    y1 = std::clamp(y1, 0, img.height);
    ImageRgb out(std::max(0, x1 - x0), std::max(0, y1 - y0));
    for (int y = 0; y < out.height; ++y)
        std::copy(img.at(x0, y0 + y), img.at(x0, y0 + y) + size_t(out.width) * 3, out.at(0, y));
    return out;
}

// The agent's view with the answer's and the truth's outlines, the numbers painted again on top of
// them (they are what the agent read), the answer's number framed in the answer's colour.
void draw_prompted(Canvas& canvas, const FigureCase& c, const RenderedView& v, int x, int y,
                   const Metrics& m) {
    canvas.image(v.image, x, y);
    const glm::vec2 o{float(x), float(y)};
    const GroundingTrace& t = *c.trace;
    const auto ok = correctness(c);
    if (c.truth_id && !(ok && *ok))
        if (const Object* tr = c.scene->find(*c.truth_id))
            draw_box(canvas, v.camera, tr->box, o, ink::truth, m.outline);
    if (t.predicted_id)
        if (const Object* p = c.scene->find(*t.predicted_id))
            draw_box(canvas, v.camera, p->box, o, answer_ink(c), m.outline);
    for (const Marker& mk : v.markers) {
        const int x0 = int(std::floor(mk.x - float(mk.width) / 2)) - 2,
                  y0 = int(std::floor(mk.y - float(mk.height) / 2)) - 2;
        const int x1 = int(std::ceil(mk.x + float(mk.width) / 2)) + 2,
                  y1 = int(std::ceil(mk.y + float(mk.height) / 2)) + 2;
        const ImageRgb part = crop(v.image, x0, y0, x1, y1);
        if (part.width > 0 && part.height > 0) canvas.image(part, x + std::max(0, x0), y + std::max(0, y0));
        if (t.predicted_id && *t.predicted_id == mk.id)
            canvas.stroke_rect(x + x0 - m.outline / 2, y + y0 - m.outline / 2, x1 - x0 + m.outline,
                               y1 - y0 + m.outline, answer_ink(c), m.outline);
    }
}

float frustum_depth(const Box& room) {
    return std::max(0.3f, 0.12f * std::max({room.size.x, room.size.y, room.size.z}));
}

void draw_overview(Canvas& canvas, const FigureCase& c, const RenderedView& v, int x, int y,
                   const Metrics& m) {
    canvas.image(v.image, x, y);
    const glm::vec2 o{float(x), float(y)};
    const GroundingTrace& t = *c.trace;
    for (const int id : t.candidate_ids)
        if (const Object* ob = c.scene->find(id))
            draw_box(canvas, v.camera, ob->box, o, ink::candidate, m.thin);
    for (const int id : t.anchor_ids)
        if (const Object* ob = c.scene->find(id)) draw_box(canvas, v.camera, ob->box, o, ink::anchor, m.thin);
    const glm::vec2 hi(float(v.camera.width), float(v.camera.height));
    for (Segment2 s : frustum_outline(v.camera, t.camera, frustum_depth(c.scene->bounds())))
        if (clip_to_rect(s, {0.0f, 0.0f}, hi)) canvas.line(o + s.a, o + s.b, ink::camera, m.thin);
    const auto ok = correctness(c);
    if (c.truth_id && !(ok && *ok))
        if (const Object* tr = c.scene->find(*c.truth_id))
            draw_box(canvas, v.camera, tr->box, o, ink::truth, m.outline);
    if (t.predicted_id)
        if (const Object* p = c.scene->find(*t.predicted_id))
            draw_box(canvas, v.camera, p->box, o, answer_ink(c), m.outline);
}

struct LegendItem {
    std::string label;
    Rgb8 color;
    bool thin;
};

std::vector<LegendItem> legend_items(const std::vector<FigureCase>& cases, const FigureOptions& o) {
    bool unknown = false, right = false, wrong = false;
    for (const auto& c : cases) {
        const auto ok = correctness(c);
        (ok ? (*ok ? right : wrong) : unknown) = true;
    }
    std::vector<LegendItem> items;
    if (unknown && !right && !wrong) items.push_back({"answer", ink::correct, false});
    if (right || (unknown && wrong)) items.push_back({"answer, correct", ink::correct, false});
    if (wrong) items.push_back({"answer, wrong", ink::wrong, false});
    if (wrong) items.push_back({"truth", ink::truth, false});
    if (std::find(o.panels.begin(), o.panels.end(), FigurePanel::Overview) != o.panels.end()) {
        items.push_back({"candidates", ink::candidate, true});
        items.push_back({"anchors", ink::anchor, true});
        items.push_back({"agent's camera", ink::camera, true});
    }
    return items;
}

// Items flowed left to right: rows of (x offset, item) that fit `width`.
struct PlacedItem {
    double x;
    int row;
    const LegendItem* item;
};

std::vector<PlacedItem> flow_legend(const std::vector<LegendItem>& items, const Metrics& m, double width,
                                    int& rows) {
    std::vector<PlacedItem> out;
    const double swatch = 1.6 * m.caption.px, space = 0.4 * m.caption.px, between = 1.2 * m.caption.px;
    double x = 0;
    rows = items.empty() ? 0 : 1;
    for (const auto& it : items) {
        const double w = swatch + space + figure::text_width(it.label, m.caption);
        if (x > 0 && x + w > width) {
            x = 0;
            ++rows;
        }
        out.push_back({x, rows - 1, &it});
        x += w + between;
    }
    return out;
}

double aspect_of(const FigureCase& c, const FigureOptions& o) {
    if (o.panels.size() == 1 && o.panels[0] == FigurePanel::Overview && c.overview_camera)
        return double(c.overview_camera->height) / double(std::max(1, c.overview_camera->width));
    return double(c.trace->camera.height) / double(std::max(1, c.trace->camera.width));
}

struct CellLayout {
    int x = 0, y = 0, width = 0;
    int panel_w = 0, panel_h = 0;
    std::vector<TextLine> caption;
};

struct Layout {
    int width = 0, height = 0;
    std::vector<TextLine> heading;
    std::vector<CellLayout> cells;
    std::vector<int> row_counts;
    std::vector<PlacedItem> legend;
    std::vector<LegendItem> legend_items;
    int legend_y = 0;
};

Layout lay_out(const std::vector<FigureCase>& cases, const FigureOptions& o, const Metrics& m, int width) {
    Layout L;
    L.width = width;
    const int inner = width - 2 * m.margin;
    const bool shared = cases.size() > 1 && std::all_of(cases.begin(), cases.end(), [&](const FigureCase& c) {
                            return c.trace->query.utterance == cases[0].trace->query.utterance;
                        });
    double y = m.margin;
    if (shared) {
        TextStyle s = m.caption_italic;
        add_wrapped(L.heading, "\u201c" + cases[0].trace->query.utterance + "\u201d", s, ink::text, m.line_h,
                    inner);
        y += lines_height(L.heading) + m.inner_gap;
    }
    L.row_counts = grid_row_counts(int(cases.size()), o.cols);
    const int panels = int(o.panels.size());
    size_t next = 0;
    for (const int k : L.row_counts) {
        const int cell_w = (inner - (k - 1) * m.gap) / k;
        const int panel_w = (cell_w - (panels - 1) * m.inner_gap) / panels;
        if (panel_w < 16)
            throw Error("figure", "too narrow for " + std::to_string(k) + " cases of " +
                                      std::to_string(panels) +
                                      " views a row: use fewer --cols or a wider --width");
        int panel_h = 0;
        double caption_h = 0;
        const size_t first = next;
        for (int i = 0; i < k; ++i, ++next) {
            CellLayout cell;
            cell.x = m.margin + i * (cell_w + m.gap);
            cell.width = cell_w;
            cell.panel_w = panel_w;
            cell.panel_h = std::max(1, int(std::lround(panel_w * aspect_of(cases[next], o))));
            cell.caption = caption_lines(cases[next], !shared, cell_w, m);
            panel_h = std::max(panel_h, cell.panel_h);
            caption_h = std::max(caption_h, lines_height(cell.caption));
            L.cells.push_back(std::move(cell));
        }
        for (size_t i = first; i < next; ++i)
            L.cells[i].y = int(std::lround(y)) + (panel_h - L.cells[i].panel_h) / 2;
        y += panel_h + m.inner_gap + caption_h + m.gap;
    }
    y -= m.gap;
    if (o.legend) {
        L.legend_items = legend_items(cases, o);
        int rows = 0;
        L.legend = flow_legend(L.legend_items, m, inner, rows);
        if (rows > 0) {
            y += m.gap / 2.0;
            L.legend_y = int(std::lround(y));
            y += rows * m.line_h;
        }
    }
    L.height = int(std::ceil(y)) + m.margin;
    return L;
}
} // namespace

FigurePanel parse_figure_panel(const std::string& name) {
    if (name == "prompted") return FigurePanel::Prompted;
    if (name == "raw") return FigurePanel::Raw;
    if (name == "overview") return FigurePanel::Overview;
    throw Error("figure view", "unknown view '" + name + "' (prompted, raw or overview)");
}

std::string to_string(FigurePanel panel) {
    switch (panel) {
    case FigurePanel::Prompted:
        return "prompted";
    case FigurePanel::Raw:
        return "raw";
    case FigurePanel::Overview:
        return "overview";
    }
    return "?";
}

FigureFormat figure_format(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return char(std::tolower(ch)); });
    if (ext == ".png") return FigureFormat::Png;
    if (ext == ".pdf") return FigureFormat::Pdf;
    if (ext == ".svg") return FigureFormat::Svg;
    throw Error(file.string(), "unknown figure format '" + ext + "' (.png, .pdf or .svg)");
}

std::string extension(FigureFormat format) {
    switch (format) {
    case FigureFormat::Png:
        return "png";
    case FigureFormat::Pdf:
        return "pdf";
    case FigureFormat::Svg:
        return "svg";
    }
    return "png";
}

std::vector<int> grid_row_counts(int cases, int cols) {
    if (cases <= 0) return {};
    cols = std::clamp(cols, 1, cases);
    std::vector<int> rows(size_t(cases / cols), cols);
    if (cases % cols) rows.push_back(cases % cols);
    return rows;
}

FigureInfo write_figure(const std::filesystem::path& file, const std::vector<FigureCase>& cases,
                        const FigureOptions& o, Renderer& renderer) {
    const FigureFormat format = figure_format(file);
    if (cases.empty()) throw Error("figure", "no case to draw");
    if (o.cols < 1) throw Error("figure", "--cols must be at least 1");
    if (o.panels.empty()) throw Error("figure", "no view to draw per case");
    if (!(o.caption_pt > 0 && o.caption_pt <= 72 && o.title_pt > 0 && o.title_pt <= 72))
        throw Error("figure", "font sizes are points between 0 and 72");
    check_dpi(o.dpi);
    for (const auto& c : cases) {
        if (!c.scene || !c.trace) throw Error("figure", "a case without its scene or trace");
        if (c.trace->prompted_image.empty())
            throw Error("figure", "query '" + c.trace->query.utterance + "' was grounded without rendering");
    }
    const int width = width_px(o.width, o.dpi);
    const Metrics m = metrics(o, width);
    const Layout L = lay_out(cases, o, m, width);
    if (L.height > kMaxFigurePx)
        throw Error("figure", std::to_string(L.height) + " px tall: more than " +
                                  std::to_string(kMaxFigurePx) + "; use more --cols or fewer cases");

    FigureInfo info;
    info.width_px = width;
    info.height_px = L.height;
    info.width_pt = format == FigureFormat::Png ? width * 72.0 / o.dpi : width_pt(o.width, o.dpi);
    info.height_pt = info.width_pt * L.height / width;
    info.row_counts = L.row_counts;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    std::unique_ptr<Canvas> canvas =
        format == FigureFormat::Png ? figure::make_png_canvas(file, width, L.height)
        : format == FigureFormat::Pdf
            ? figure::make_pdf_canvas(file, width, L.height, info.width_pt, info.height_pt)
            : figure::make_svg_canvas(file, width, L.height, info.width_pt, info.height_pt);

    draw_lines(*canvas, L.heading, m.margin, m.margin);
    for (size_t i = 0; i < cases.size(); ++i) {
        const FigureCase& c = cases[i];
        const CellLayout& cell = L.cells[i];
        int x = cell.x;
        for (const FigurePanel p : o.panels) {
            RenderedView v;
            if (p == FigurePanel::Overview)
                v = figure::render_overview(c, cell.panel_w, cell.panel_h, o.light_overview, renderer);
            else
                v = figure::render_agent_view(c, cell.panel_w, cell.panel_h, p == FigurePanel::Prompted,
                                              renderer);
            info.view_px.emplace_back(v.image.width, v.image.height);
            if (p == FigurePanel::Overview)
                draw_overview(*canvas, c, v, x, cell.y, m);
            else if (p == FigurePanel::Prompted)
                draw_prompted(*canvas, c, v, x, cell.y, m);
            else
                canvas->image(v.image, x, cell.y);
            x += cell.panel_w + m.inner_gap;
        }
    }
    // Captions start under the tallest view of their row.
    for (size_t first = 0, r = 0; r < L.row_counts.size(); first += size_t(L.row_counts[r]), ++r) {
        int bottom = 0;
        for (size_t i = first; i < first + size_t(L.row_counts[r]); ++i)
            bottom = std::max(bottom, L.cells[i].y + L.cells[i].panel_h);
        for (size_t i = first; i < first + size_t(L.row_counts[r]); ++i)
            draw_lines(*canvas, L.cells[i].caption, L.cells[i].x, bottom + m.inner_gap);
    }
    const double swatch = 1.6 * m.caption.px, space = 0.4 * m.caption.px;
    for (const PlacedItem& p : L.legend) {
        const double x = m.margin + p.x, y = L.legend_y + p.row * m.line_h;
        const double mid = y + 0.5 * m.line_h;
        canvas->line({float(x), float(mid)}, {float(x + swatch), float(mid)}, p.item->color,
                     p.item->thin ? m.thin : m.outline);
        canvas->text(x + swatch + space, y + 0.8 * m.line_h, p.item->label, m.caption, ink::text);
    }
    canvas->finish();
    return info;
}

} // namespace sg
