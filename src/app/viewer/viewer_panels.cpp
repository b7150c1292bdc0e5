// The viewer's Dear ImGui panels. Together with src/gl/gui_overlay.cpp, the only place that
// speaks ImGui.

#include "app/viewer/viewer_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/viewer/plot_axis.h"
#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {
namespace {

// log10 of the plotted values stops here: an exact zero would be −∞.
constexpr double kPlotFloor = 1e-9;

void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// A log-scale line plot of the session's convergence, against steps or against seconds,
// drawn directly (ImGui's PlotLines spaces points evenly, which time samples are not).
void convergence_plot(const char* id, const std::vector<ConvergenceSample>& history,
                      bool against_time) {
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 80.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 corner(origin.x + size.x, origin.y + size.y);
  draw->AddRectFilled(origin, corner, IM_COL32(20, 20, 28, 255));
  draw->AddRect(origin, corner, IM_COL32(90, 90, 110, 255));
  if (history.empty()) return;

  double x_max = 0.0, y_min = 0.0, y_top = std::log10(kPlotFloor);
  for (const ConvergenceSample& s : history) {
    x_max = std::max(x_max, against_time ? s.seconds : static_cast<double>(s.steps));
    const double y = std::log10(std::max(s.value, kPlotFloor));
    y_min = std::min(y_min, y);
    y_top = std::max(y_top, y);
  }
  y_min = std::floor(y_min);
  // The decade above the largest value, no emptier one (an unshot fraction starts at 1e0).
  const double y_max = std::max(y_min + 1.0, std::ceil(y_top));
  if (x_max <= 0.0) x_max = 1.0;
  // The labels sit in a gutter on the left, so the curve, which starts at the top left, never
  // runs through them.
  const float pad = 4.0f, gutter = ImGui::CalcTextSize("1e-10").x + 2 * pad;
  auto to_screen = [&](double x, double y) {
    return ImVec2(
        origin.x + gutter + static_cast<float>(x / x_max) * (size.x - gutter - pad),
        origin.y + pad + static_cast<float>((y_max - y) / (y_max - y_min)) * (size.y - 2 * pad));
  };
  // A grid line per decade, and a label on each that has room (plot_axis.h).
  for (double decade = y_min; decade <= y_max; decade += 1.0) {
    const ImVec2 a = to_screen(0.0, decade), b = to_screen(x_max, decade);
    draw->AddLine(a, b, IM_COL32(50, 50, 65, 255));
  }
  const float text_height = ImGui::GetTextLineHeight();
  for (const DecadeLabel& l :
       decade_labels(static_cast<int>(y_min), static_cast<int>(y_max), size.y, pad, text_height)) {
    char label[16];
    std::snprintf(label, sizeof label, "1e%d", l.decade);
    const float width = ImGui::CalcTextSize(label).x;
    draw->AddText(ImVec2(origin.x + gutter - pad - width, origin.y + l.text_y),
                  IM_COL32(130, 130, 150, 255), label);
  }
  std::vector<ImVec2> points;
  points.reserve(history.size());
  for (const ConvergenceSample& s : history) {
    const double x = against_time ? s.seconds : static_cast<double>(s.steps);
    points.push_back(to_screen(x, std::log10(std::max(s.value, kPlotFloor))));
  }
  draw->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(255, 200, 60, 255),
                    ImDrawFlags_None, 1.5f);
  char range[64];
  if (against_time)
    std::snprintf(range, sizeof range, "%.2f s", x_max);
  else
    std::snprintf(range, sizeof range, "%d steps", static_cast<int>(x_max));
  const ImVec2 text = ImGui::CalcTextSize(range);
  draw->AddText(ImVec2(corner.x - text.x - pad, corner.y - text.y - pad),
                IM_COL32(130, 130, 150, 255), range);
}

void solver_panel(ViewerUiState* ui, ViewerControls* controls, const ProgressiveSession& session) {
  RadiosityOptions& o = ui->radiosity;
  // The direct solve is the CLI's, not a live method.
  const SolverMethod live[] = {SolverMethod::southwell, SolverMethod::gauss_seidel,
                               SolverMethod::jacobi, SolverMethod::hierarchical};
  const char* methods[] = {"Southwell (shooting)", "Gauss-Seidel", "Jacobi", "Hierarchical"};
  int method = 0;
  for (int i = 0; i < 4; ++i)
    if (live[i] == o.solver.method) method = i;
  if (ImGui::Combo("method", &method, methods, 4)) o.solver.method = live[method];
  if (o.solver.method == SolverMethod::hierarchical) {
    // Log scale: the threshold spans decades.
    float exponent = static_cast<float>(std::log10(o.solver.hierarchical_threshold));
    if (ImGui::SliderFloat("log10 threshold", &exponent, -7.0f, -2.0f, "%.1f"))
      o.solver.hierarchical_threshold = std::pow(10.0, static_cast<double>(exponent));
    ImGui::SliderInt("link rays", &o.solver.link_rays, 1, 64);
    ImGui::Text("%zu links, %zu clusters", session.state().links, session.state().clusters);
  }
  int back_end = o.form_factors == FormFactorMethod::hemicube ? 0 : 1;
  const char* back_ends[] = {"hemicube (GL)", "ray-cast"};
  if (ImGui::Combo("form factors", &back_end, back_ends, 2))
    o.form_factors = back_end == 0 ? FormFactorMethod::hemicube : FormFactorMethod::raycast;
  if (o.form_factors == FormFactorMethod::hemicube) {
    int resolution_index = 0;
    const int resolutions[] = {64, 128, 256, 512, 1024};
    const char* names[] = {"64", "128", "256", "512", "1024"};
    for (int i = 0; i < 5; ++i)
      if (resolutions[i] == o.hemicube_resolution) resolution_index = i;
    if (ImGui::Combo("hemicube resolution", &resolution_index, names, 5))
      o.hemicube_resolution = resolutions[resolution_index];
  } else {
    ImGui::SliderInt("shadow rays", &o.shadow_rays, 1, 64);
  }
  // Both re-mesh, so they apply on Enter (or a +/- click), not on every keystroke.
  // The size in use: the scene's default where none was given (shown, not set, until Enter).
  const float default_patch = default_patch_size(session.scene());
  float patch = o.meshing.patch_size > 0.0f ? o.meshing.patch_size : default_patch;
  if (ImGui::InputFloat("patch size", &patch, 0.0f, 0.0f, "%.4g",
                        ImGuiInputTextFlags_EnterReturnsTrue) &&
      (o.meshing.patch_size > 0.0f || patch != default_patch))
    o.meshing.patch_size = std::max(patch, 0.0f);
  help_marker("longest patch edge in scene units; 0: a fifth of the scene's radius. Enter applies");
  int k = o.meshing.elements_per_patch;
  if (ImGui::InputInt("elements per patch", &k, 1, 1, ImGuiInputTextFlags_EnterReturnsTrue))
    o.meshing.elements_per_patch = std::clamp(k, 1, 16);
  help_marker("each patch is split into k x k elements");
  ImGui::Checkbox("overshooting", &o.solver.overshooting);
  ImGui::SameLine();
  ImGui::Checkbox("ambient term", &o.ambient);
  ImGui::Text("%zu patches, %zu elements", session.patch_count(), session.element_count());

  ImGui::Separator();
  if (ImGui::Button(session.running() ? "Pause (Space)" : "Run (Space)"))
    controls->toggle_running = true;
  ImGui::SameLine();
  if (ImGui::Button("Step (N)")) controls->step = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset (Backspace)")) controls->reset = true;
  ImGui::SetNextItemWidth(80.0f);
  ImGui::InputInt("##steps", &ui->steps_to_run, 1, 10);
  ui->steps_to_run = std::clamp(ui->steps_to_run, 1, 100000);
  ImGui::SameLine();
  if (ImGui::Button("Run N steps")) controls->steps_requested += ui->steps_to_run;
}

// The light from outside (scene/sky.h): a change restarts the solve, and the ray-traced view.
void sky_panel(ViewerUiState* ui) {
  Sky& sky = ui->sky;
  int model = static_cast<int>(sky.model);
  const char* models[] = {"none", "uniform", "overcast (CIE)"};
  if (ImGui::Combo("sky", &model, models, 3)) sky.model = static_cast<SkyModel>(model);
  help_marker("a sky at infinity over the upper hemisphere (+Y up), shot before the first step");
  if (sky.has_sky()) {
    float radiance = sky.zenith();
    if (ImGui::DragFloat("zenith radiance", &radiance, 0.002f, 1e-3f, 1e3f, "%.4g",
                         ImGuiSliderFlags_Logarithmic))
      sky.zenith_radiance = std::max(radiance, 1e-6f);
    ImGui::Text("an open floor receives %.3g W/m2",
                sky.unoccluded_irradiance(glm::vec3(0.0f, 1.0f, 0.0f)));
    ImGui::SliderInt("sky rays", &ui->radiosity.solver.sky_rays, 1, 256);
    help_marker("rays an element for the sky's visibility, stratified");
  }
  ImGui::Checkbox("sun", &sky.sun.on);
  if (sky.sun.on) {
    ImGui::SliderFloat("azimuth", &sky.sun.azimuth_deg, -180.0f, 180.0f, "%.0f deg");
    help_marker("from +Z (a glTF model's front) towards +X");
    ImGui::SliderFloat("elevation", &sky.sun.elevation_deg, 0.0f, 90.0f, "%.0f deg");
    ImGui::DragFloat("irradiance", &sky.sun.irradiance, 0.01f, 0.0f, 1e4f, "%.3g W/m2");
    sky.sun.irradiance = std::max(sky.sun.irradiance, 0.0f);
  }
}

void display_panel(ViewerUiState* ui, ViewerControls* controls, const ProgressiveSession& session) {
  ImGui::SliderFloat("exposure (EV)", &ui->display.exposure_ev, -10.0f, 10.0f, "%.1f");
  int tone = ui->display.tone_map == ToneMap::reinhard ? 1 : 0;
  const char* tones[] = {"clamp", "Reinhard"};
  if (ImGui::Combo("tone map", &tone, tones, 2))
    ui->display.tone_map = tone == 1 ? ToneMap::reinhard : ToneMap::clamp;
  int edges = static_cast<int>(ui->edges);
  const char* edge_names[] = {"none", "patches", "elements"};
  ImGui::Combo("edges", &edges, edge_names, 3);
  ui->edges = static_cast<EdgeOverlay>(edges);
  ImGui::Checkbox("false colour: unshot power", &ui->false_color);
  help_marker("log scale over four decades below the largest: blue none, yellow most");
  bool gather = ui->radiosity.vertex_gather_rays > 0;
  if (ImGui::Checkbox("final gather at the vertices", &gather))
    ui->radiosity.vertex_gather_rays = gather ? 256 : 0;
  help_marker(
      "once the solve has converged (or is paused): each vertex's value from its own shadow rays "
      "and a gather over the solution, instead of the average of its elements");
  if (gather) {
    ImGui::SliderInt("gather rays", &ui->radiosity.vertex_gather_rays, 16, 1024);
    if (session.gather_seconds() > 0.0) ImGui::Text("gathered in %.2f s", session.gather_seconds());
  }
  if (ImGui::Button("Screenshot (F12)")) controls->screenshot = true;
  ImGui::SameLine();
  if (ImGui::Button(ui->raytraced ? "Gouraud view (R)" : "Ray-traced view (R)"))
    controls->raytrace = true;
  int scale_index = ui->raytrace_scale >= 4 ? 2 : ui->raytrace_scale - 1;
  const char* scales[] = {"full", "1/2", "1/4"};
  if (ImGui::Combo("ray-traced resolution", &scale_index, scales, 3))
    ui->raytrace_scale = scale_index == 2 ? 4 : scale_index + 1;
  if (!ui->raytrace_status.empty()) ImGui::TextUnformatted(ui->raytrace_status.c_str());
}

void stats_panel(const ProgressiveSession& session, const FrameStats& stats) {
  const double seconds = session.solve_seconds();
  ImGui::Text("steps %d   %s %.3g %%", session.steps(), session.shooting() ? "unshot" : "residual",
              100.0 * session.unshot_fraction());
  ImGui::Text("solve time %.2f s   %.0f %s/s", seconds,
              seconds > 0.0 ? session.steps() / seconds : 0.0,
              session.shooting() ? "shots" : "sweeps");
  ImGui::Text("frame %.1f ms (%.0f fps): solve %.1f, drawing %.1f%s", stats.frame_ms, stats.fps,
              stats.solve_ms, stats.other_ms,
              session.converged()  ? "   converged"
              : session.diverged() ? "   diverged: the form factors sum past 1"
              : session.running()  ? ""
                                   : "   paused");
  ImGui::TextUnformatted(session.shooting() ? "log10 unshot fraction, against steps"
                                            : "log10 residual, against sweeps");
  convergence_plot("##plot_steps", session.history(), false);
  ImGui::TextUnformatted("... and against solve time");
  convergence_plot("##plot_time", session.history(), true);
}

void surfaces_panel(ViewerUiState* ui, const ProgressiveSession& session) {
  const std::vector<SurfaceRadiosity> table = session.surface_table();
  ImGui::TextDisabled("edit rho or E: the solve continues from where it is");
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_Resizable;
  if (!ImGui::BeginTable("surfaces", 4, flags, ImVec2(0.0f, 260.0f))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("surface");
  ImGui::TableSetupColumn("reflectance rho");
  ImGui::TableSetupColumn("emission E (W/m2)");
  ImGui::TableSetupColumn("mean B (W/m2)");
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(table.size()));
  while (clipper.Step()) {
    for (int s = clipper.DisplayStart; s < clipper.DisplayEnd; ++s) {
      ImGui::PushID(s);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(table[s].name.c_str());
      SurfaceEdit edit = session.surface_material(s);
      bool changed = false;
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(-1.0f);
      changed |= ImGui::ColorEdit3("##rho", &edit.reflectance.x, ImGuiColorEditFlags_Float);
      // A textured surface's rho above is the factor its texture multiplies; its mean here.
      const Scene& scene = session.scene();
      if (static_cast<std::size_t>(s) < scene.surfaces.size() &&
          scene.materials[scene.surfaces[s].material].textured()) {
        const glm::dvec3& rho = table[s].reflectance;
        ImGui::TextDisabled("textured, mean %.3g %.3g %.3g", rho.x, rho.y, rho.z);
      }
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(-1.0f);
      changed |= ImGui::DragFloat3("##E", &edit.emission.x, 0.1f, 0.0f, 1e6f, "%.2f");
      if (changed) ui->edits.emplace_back(s, edit);
      ImGui::TableNextColumn();
      const glm::dvec3& b = table[s].radiosity;
      ImGui::Text("%.3g %.3g %.3g", b.x, b.y, b.z);
      ImGui::PopID();
    }
  }
  ImGui::EndTable();
}

void comparison_panel(ViewerUiState* ui, const StepComparison* comparison,
                      const std::vector<std::uintptr_t>& thumbnails, int width, int height) {
  if (ImGui::Button("Live view")) ui->selected_snapshot = -1;
  ImGui::SameLine();
  if (ImGui::Button("Recompute")) ui->comparison_requested = true;
  ImGui::SameLine();
  ImGui::TextDisabled("top: Southwell, a shot a step; bottom: Gauss-Seidel, a patch's row a step");
  if (!comparison->done()) ImGui::ProgressBar(static_cast<float>(comparison->progress()));
  const std::vector<StepSnapshot>& shots = comparison->snapshots();
  const std::size_t per_row = comparison->checkpoints().size();
  const float scale = 0.5f;
  if (!ImGui::BeginTable("strip", static_cast<int>(per_row), ImGuiTableFlags_SizingFixedSame))
    return;
  for (std::size_t i = 0; i < shots.size() && i < thumbnails.size(); ++i) {
    ImGui::TableNextColumn();
    ImGui::PushID(static_cast<int>(i));
    const bool selected = ui->selected_snapshot == static_cast<int>(i);
    if (selected) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(1.0f, 0.7f, 0.1f, 1.0f));
    // ImTextureID is a void* for the OpenGL 3 back end: the texture name.
    if (ImGui::ImageButton(reinterpret_cast<ImTextureID>(thumbnails[i]),
                           ImVec2(width * scale, height * scale))) {
      ui->selected_snapshot = static_cast<int>(i);
    }
    if (selected) ImGui::PopStyleColor();
    ImGui::Text("%s %d", shots[i].method == "Southwell" ? "Southwell" : "G-S", shots[i].steps);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

void draw_viewer_panels(ViewerUiState* ui, ViewerControls* controls,
                        const ProgressiveSession& session, const FrameStats& stats,
                        const StepComparison* comparison,
                        const std::vector<std::uintptr_t>& thumbnails, int thumbnail_width,
                        int thumbnail_height) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kPanelStripWidth - 16, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("radlab")) {
    char path[1024];
    std::snprintf(path, sizeof path, "%s", ui->open_path.c_str());
    ImGui::SetNextItemWidth(-60.0f);
    const bool enter =
        ImGui::InputText("##open", path, sizeof path, ImGuiInputTextFlags_EnterReturnsTrue);
    ui->open_path = path;
    ImGui::SameLine();
    if ((ImGui::Button("Open") || enter) && !ui->open_path.empty())
      controls->open_paths.push_back(ui->open_path);
    if (!ui->message.empty()) ImGui::TextWrapped("%s", ui->message.c_str());

    if (ImGui::CollapsingHeader("Solver", ImGuiTreeNodeFlags_DefaultOpen))
      solver_panel(ui, controls, session);
    if (ImGui::CollapsingHeader("Sky and sun",
                                ui->sky.lights() ? ImGuiTreeNodeFlags_DefaultOpen : 0))
      sky_panel(ui);
    if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen))
      display_panel(ui, controls, session);
    if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen))
      stats_panel(session, stats);
    if (ImGui::CollapsingHeader("Surfaces")) surfaces_panel(ui, session);
    if (!comparison && ImGui::Button("Step comparison: Gauss-Seidel vs Southwell"))
      ui->comparison_requested = true;
  }
  ImGui::End();

  // The strip gets its own window along the bottom edge, two rows of thumbnails.
  if (comparison) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float strip_height = 2.0f * (thumbnail_height * 0.5f + 40.0f) + 70.0f;
    ImGui::SetNextWindowPos(ImVec2(display.x - 8.0f, display.y - 8.0f), ImGuiCond_FirstUseEver,
                            ImVec2(1.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(4.0f * (thumbnail_width * 0.5f + 16.0f) + 16.0f, strip_height),
                             ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    bool open = true;
    if (ImGui::Begin("Step comparison", &open))
      comparison_panel(ui, comparison, thumbnails, thumbnail_width, thumbnail_height);
    ImGui::End();
    if (!open) ui->close_comparison = true;
  }
}

}  // namespace radlab
