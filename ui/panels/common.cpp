#include "panels/common.h"

#include "shell/theme.h"

#include <algorithm>
#include <cstdio>

namespace sg::ui {

namespace {
bool has(const std::vector<int>& v, int id) {
    return std::find(v.begin(), v.end(), id) != v.end();
}
} // namespace

Roles roles_in(const GroundingTrace* t, std::optional<int> truth, int id) {
    Roles r;
    if (t) {
        r.candidate = has(t->candidate_ids, id);
        r.anchor = has(t->anchor_ids, id);
        r.predicted = t->predicted_id && *t->predicted_id == id;
    }
    r.truth = truth && *truth == id;
    return r;
}

std::optional<bool> is_correct(const GroundingTrace& t, std::optional<int> truth) {
    if (!truth) return std::nullopt;
    return t.predicted_id && *t.predicted_id == *truth;
}

ImU32 answer_color(const GroundingTrace& t, std::optional<int> truth) {
    const auto ok = is_correct(t, truth);
    if (!t.predicted_id) return colors::wrong;
    return ok && !*ok ? colors::wrong : colors::predicted;
}

std::string object_label(const Scene& scene, int id) {
    const Object* o = scene.find(id);
    return "id " + std::to_string(id) + (o ? " " + o->label : std::string());
}

std::string answer_text(const GroundingTrace& t, const Scene* scene, std::optional<int> truth) {
    if (!t.predicted_id)
        return "no answer: " + (t.error.empty() ? std::string("the agent named no object") : t.error);
    std::string s = scene ? object_label(*scene, *t.predicted_id) : "id " + std::to_string(*t.predicted_id);
    if (const auto ok = is_correct(t, truth))
        s += *ok ? "  - correct" : "  - wrong (truth " + (scene ? object_label(*scene, *truth) : "") + ")";
    return s;
}

std::string box_text(const Box& b) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "centre (%.2f, %.2f, %.2f)  size (%.2f, %.2f, %.2f)", b.center.x,
                  b.center.y, b.center.z, b.size.x, b.size.y, b.size.z);
    return buf;
}

void help_marker(const char* text) {
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

void legend_item(ImDrawList* list, ImVec2& cursor, ImU32 color, const char* label) {
    const float h = ImGui::GetFontSize();
    list->AddRectFilled(ImVec2(cursor.x, cursor.y + h * 0.2f),
                        ImVec2(cursor.x + h * 0.6f, cursor.y + h * 0.8f), color, 2.0f);
    list->AddText(ImVec2(cursor.x + h * 0.85f, cursor.y), IM_COL32(235, 235, 235, 255), label);
    cursor.y += h * 1.25f;
}

void colored_dot(ImU32 color, bool filled) {
    const float h = ImGui::GetTextLineHeight();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 c(p.x + h * 0.4f, p.y + h * 0.5f);
    if (filled)
        dl->AddCircleFilled(c, h * 0.28f, color);
    else
        dl->AddCircle(c, h * 0.28f, color, 0, 1.5f);
    ImGui::Dummy(ImVec2(h * 0.8f, h));
}

} // namespace sg::ui
