// Placeholder translation unit until the inspector lands (issue [gui]).
namespace sg::ui {
int version() { return 1; }
} // namespace sg::ui
