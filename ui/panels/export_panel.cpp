// Export: figures for papers and bug reports. The grounding image (as the agent saw it, resampled to
// the chosen size), the strategy comparison grid (core's contact sheet, as `seeground compare` writes
// it), or the 3D view re-rendered at the chosen size with its outlines.
#include "panels/common.h"
#include "panels/panels.h"
#include "prompt/contact_sheet.h"
#include "shell/actions.h"
#include "shell/layout.h"
#include "shell/theme.h"
#include "util/error.h"

#include <imgui_stdlib.h>

namespace sg::ui {

namespace {
const char* const kWhat[] = {"grounding image (prompted)", "grounding image (raw)", "compare grid",
                             "3D view"};
const char* const kDefaultNames[] = {"grounding.png", "grounding_raw.png", "compare.png", "view3d.png"};

struct ExportPanelState {
    int what = 0;
    int width = 1600, height = 1600;
    std::string folder = "out/gui";
    std::string last, error;
};

ImageRgb compare_grid(const AppState& app, int width) {
    std::vector<Tile> tiles;
    for (const auto& t : app.compare) {
        Tile tile;
        tile.image = t->prompted_image;
        tile.caption = strategy_name(t->view) + ": " + answer_text(*t, app.scene.scene.get(), std::nullopt);
        tile.subcaption = std::to_string(t->markers.size()) + " markers, " +
                          std::to_string(t->hidden_ids.size()) + " hidden";
        if (const auto ok = is_correct(*t, app.compare_truth)) tile.frame = *ok ? 1 : 2;
        tiles.push_back(std::move(tile));
    }
    return tiles.empty() ? ImageRgb() : contact_sheet(tiles, 3, std::max(64, width / 3));
}
} // namespace

ImageRgb export_image(AppState& app, int what, int width, int height) {
    const GroundingTrace* t = app.trace.get();
    switch (what) {
    case 0:
    case 1: {
        if (!t) throw Error("export", "no grounding image yet: run a query first");
        const ImageRgb& img = what == 0 ? t->prompted_image : t->raw_image;
        if (img.empty()) throw Error("export", "this run had rendering switched off");
        return img.width == width && img.height == height ? img : resize(img, width, height);
    }
    case 2: {
        ImageRgb grid = compare_grid(app, width);
        if (grid.empty()) throw Error("export", "no comparison yet: press Compare strategies first");
        return grid;
    }
    default:
        if (!app.scene.scene) throw Error("export", "no scene is open");
        return render_view3d_image(app, width, height);
    }
}

std::string export_to(AppState& app, int what, int width, int height, const std::filesystem::path& file) {
    const ImageRgb img = export_image(app, what, width, height);
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    write_png(file, img);
    return std::filesystem::absolute(file).string() + " (" + std::to_string(img.width) + "x" +
           std::to_string(img.height) + ")";
}

void export_panel(AppState& app) {
    static ExportPanelState st;
    if (!app.show_export) return;
    place_window(app, kExportWindow);
    if (!ImGui::Begin(kExportWindow, &app.show_export, ImGuiWindowFlags_NoCollapse)) return ImGui::End();
    app.log.submitted(kExportWindow);
    for (int i = 0; i < 4; ++i)
        ImGui::RadioButton(kWhat[i], &st.what, i);
    ImGui::Separator();
    if (st.what == 2) {
        ImGui::InputInt("width", &st.width, 100);
        ImGui::TextDisabled("3 tiles per row; the height follows");
    } else {
        ImGui::InputInt("width", &st.width, 100);
        ImGui::InputInt("height", &st.height, 100);
        if (st.what < 2)
            ImGui::TextDisabled("resampled from the %s image the agent saw",
                                app.trace ? (std::to_string(app.trace->prompted_image.width) + " px").c_str()
                                          : "");
    }
    st.width = std::clamp(st.width, 64, 8192);
    st.height = std::clamp(st.height, 64, 8192);
    ImGui::InputText("folder", &st.folder);
    const std::filesystem::path file = std::filesystem::path(st.folder) / kDefaultNames[st.what];
    ImGui::TextDisabled("-> %s", file.string().c_str());
    if (ImGui::Button("Save PNG")) {
        try {
            st.last = "saved " + export_to(app, st.what, st.width, st.height, file);
            st.error.clear();
            set_status(app, st.last);
        } catch (const std::exception& e) {
            st.error = e.what();
        }
    }
    if (!st.last.empty()) ImGui::TextWrapped("%s", st.last.c_str());
    if (!st.error.empty()) ImGui::TextColored(to_vec4(colors::wrong), "%s", st.error.c_str());
    ImGui::End();
}

} // namespace sg::ui
