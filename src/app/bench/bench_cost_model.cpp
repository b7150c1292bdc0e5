#include "app/bench/bench_cost_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include <Eigen/Dense>

#include "app/bench/bench_report.h"
#include "app/pipeline/time_budget.h"

namespace radlab {
namespace {

std::string coefficients_text(const std::vector<double>& c) {
  std::string text;
  for (std::size_t i = 0; i < c.size(); ++i)
    text += (i ? ", " : "") + formatted_or_dash("%.3g", c[i]);
  return text;
}

// One model over the samples: its terms per sample and what was measured.
struct ModelData {
  std::vector<double> terms;  // row-major
  std::vector<double> measured;
  std::vector<std::string> scene;
  int columns = 0;
};

ModelData render_data(const std::vector<CostSample>& samples, FrameRenderer renderer) {
  ModelData d;
  d.columns = kRenderCostTerms;
  for (const CostSample& s : samples) {
    // A render the deadline cut short drew fewer passes than the model counts.
    if (!s.stages.parsed || !(s.stages.render > 0.0) || s.stages.frame_renderer != renderer ||
        s.stages.samples_drawn < s.stages.supersample * s.stages.supersample)
      continue;
    const RenderCostTerms t =
        render_cost_terms(s.stages.drawn_triangles, s.stages.supersample, s.width, s.height,
                          s.stages.edge_supersample, s.stages.edge_pixels, renderer);
    d.terms.insert(d.terms.end(), t.begin(), t.end());
    d.measured.push_back(s.stages.render);
    d.scene.push_back(s.scene);
  }
  return d;
}

ModelData setup_data(const std::vector<CostSample>& samples) {
  ModelData d;
  d.columns = 2;
  for (const CostSample& s : samples) {
    const double setup = s.stages.load + s.stages.mesh;
    if (!s.stages.parsed || !(setup > 0.0)) continue;
    d.terms.insert(d.terms.end(), {1.0, s.stages.triangles});
    d.measured.push_back(setup);
    d.scene.push_back(s.scene);
  }
  return d;
}

double predict(const ModelData& d, std::size_t row, const std::vector<double>& c) {
  double p = 0.0;
  for (int j = 0; j < d.columns; ++j) p += c[j] * d.terms[row * d.columns + j];
  return p;
}

// measured / predicted per scene: the lowest and the highest over its runs.
std::map<std::string, std::pair<double, double>> ratios_by_scene(const ModelData& d,
                                                                 const std::vector<double>& c) {
  std::map<std::string, std::pair<double, double>> out;
  for (std::size_t i = 0; i < d.measured.size(); ++i) {
    const double r = d.measured[i] / predict(d, i, c);
    auto [it, fresh] = out.try_emplace(d.scene[i], r, r);
    if (!fresh) it->second = {std::min(it->second.first, r), std::max(it->second.second, r)};
  }
  return out;
}

// The worst factor either way: max(measured / predicted, predicted / measured).
double worst_factor(const ModelData& d, const std::vector<double>& c) {
  double worst = kNotMeasured;
  for (std::size_t i = 0; i < d.measured.size(); ++i) {
    const double r = d.measured[i] / predict(d, i, c);
    const double f = std::max(r, 1.0 / r);
    if (std::isnan(worst) || f > worst) worst = f;
  }
  return worst;
}

std::string model_section(const char* name, const char* formula, const ModelData& d,
                          const std::vector<double>& code) {
  std::string md = std::string("## ") + name + "\n\n" + formula + "\n\n";
  if (d.measured.size() < static_cast<std::size_t>(d.columns)) {
    return md + "Too few runs to fit (" + std::to_string(d.measured.size()) + ").\n\n";
  }
  const std::vector<double> fitted = fit_relative_nonnegative(d.terms, d.measured, d.columns);
  md += "| coefficients | values | worst factor over " + std::to_string(d.measured.size()) +
        " runs |\n|---|---|---|\n";
  md += "| in the code (stage_costs.cpp) | " + coefficients_text(code) + " | " +
        formatted_or_dash("%.2f", worst_factor(d, code)) + " |\n";
  md += "| fitted on this run | " + coefficients_text(fitted) + " | " +
        formatted_or_dash("%.2f", worst_factor(d, fitted)) + " |\n\n";
  md += "| scene | measured / predicted, code | fitted |\n|---|---|---|\n";
  const auto by_code = ratios_by_scene(d, code), by_fit = ratios_by_scene(d, fitted);
  for (const auto& [scene, range] : by_code) {
    const auto& fit = by_fit.at(scene);
    md += "| " + std::filesystem::path(scene).filename().string() + " | " +
          formatted_or_dash("%.2f", range.first) + "–" + formatted_or_dash("%.2f", range.second) +
          " | " + formatted_or_dash("%.2f", fit.first) + "–" +
          formatted_or_dash("%.2f", fit.second) + " |\n";
  }
  return md + "\n";
}

}  // namespace

RenderStages parse_render_stages(const std::string& log) {
  RenderStages s;
  const std::size_t at = log.find("stages: ");
  if (at == std::string::npos) return s;
  int ss_x = 0, ss_y = 0;
  const int read = std::sscanf(
      log.c_str() + at,
      "stages: load %lf s, mesh %lf s, solve %lf s, gather %lf s, render %lf s (predicted %lf s, "
      "%dx%d samples, %d drawn, %lf triangles), total %lf s",
      &s.load, &s.mesh, &s.solve, &s.gather, &s.render, &s.predicted_render, &ss_x, &ss_y,
      &s.samples_drawn, &s.triangles, &s.total);
  s.parsed = read == 11 && ss_x == ss_y && ss_x > 0;
  s.supersample = ss_x;
  // The edges' field came later: a line without it drew none.
  const std::size_t edges = log.find(", edges ", at);
  const std::size_t line_end = log.find('\n', at);
  s.drawn_triangles = s.triangles;
  if (s.parsed && edges != std::string::npos && edges < line_end) {
    int ex = 0, ey = 0;
    long long pixels = 0;
    double drawn = 0.0;
    const int fields =
        std::sscanf(log.c_str() + edges, ", edges %dx%d on %lld pixels, %lf triangles drawn", &ex,
                    &ey, &pixels, &drawn);
    if (fields >= 3 && ex == ey && ex >= 0 && pixels >= 0) {
      s.edge_supersample = ex;
      s.edge_pixels = pixels;
      if (fields == 4 && drawn > 0.0) s.drawn_triangles = drawn;
    }
  }
  const std::size_t frame = log.find(", frame embree", at);
  if (s.parsed && frame != std::string::npos && frame < line_end)
    s.frame_renderer = FrameRenderer::embree;
  return s;
}

std::vector<double> fit_relative_nonnegative(const std::vector<double>& a,
                                             const std::vector<double>& b, int columns) {
  const int rows = static_cast<int>(b.size());
  std::vector<bool> active(columns, true);
  std::vector<double> x(columns, 0.0);
  for (int round = 0; round < columns; ++round) {
    std::vector<int> used;
    for (int j = 0; j < columns; ++j)
      if (active[j]) used.push_back(j);
    if (used.empty()) break;
    // Each row divided by what it measured: the fit weighs a 10 ms render's error as much as a
    // second's.
    Eigen::MatrixXd m(rows, static_cast<int>(used.size()));
    Eigen::VectorXd ones = Eigen::VectorXd::Ones(rows);
    for (int i = 0; i < rows; ++i)
      for (std::size_t k = 0; k < used.size(); ++k)
        m(i, static_cast<int>(k)) = a[static_cast<std::size_t>(i) * columns + used[k]] / b[i];
    const Eigen::VectorXd solution = m.colPivHouseholderQr().solve(ones);
    int most_negative = -1;
    double lowest = 0.0;
    for (std::size_t k = 0; k < used.size(); ++k) {
      if (solution[static_cast<int>(k)] < lowest) {
        lowest = solution[static_cast<int>(k)];
        most_negative = used[k];
      }
    }
    std::fill(x.begin(), x.end(), 0.0);
    for (std::size_t k = 0; k < used.size(); ++k) x[used[k]] = solution[static_cast<int>(k)];
    if (most_negative < 0) return x;
    active[most_negative] = false;
  }
  for (double& v : x) v = std::max(v, 0.0);
  return x;
}

std::string cost_model_report(const std::vector<CostSample>& samples) {
  std::string md =
      "# Cost model\n\n"
      "What `render --time-limit` decides from predicted costs (stage_costs.cpp), fitted to the "
      "stages its runs above reported (`stages:` on stdout), over every scene at once: least "
      "squares on the relative error, coefficients kept non-negative. The worst factor is the "
      "largest of measured / predicted and its inverse; the chooser's coefficients should be "
      "the fitted ones of a quiet run. Only the runs that drew the Gouraud view report their "
      "stages: those the time limit traced (from 8 s, from 1.2 s on a model, or with no emitter "
      "in view) are not in the fit.\n\n";
  const RenderCostTerms& rays = render_cost_coefficients(FrameRenderer::embree);
  md += model_section(
      "Gouraud render by camera rays (`frame embree`, what `--time-limit` draws with)",
      "seconds = c0 + c1·T + c3·N + c4·N·T (T triangles drawn, N samples, the emitters' edges' "
      "included; c2 and c5 are GL's draws)",
      render_data(samples, FrameRenderer::embree), std::vector<double>(rays.begin(), rays.end()));
  const RenderCostTerms& render = render_cost_coefficients(FrameRenderer::opengl);
  md += model_section(
      "Gouraud render by OpenGL (`frame opengl`: a textured scene, or --frame-renderer opengl)",
      "seconds = c0 + c1·T + c2·(D − 1)·T + c3·N + c4·N·T + c5·D (T triangles drawn, D draws, "
      "N samples; the emitters' edges' draws and samples included)",
      render_data(samples, FrameRenderer::opengl),
      std::vector<double>(render.begin(), render.end()));
  const SetupCostTerms& setup = setup_cost_coefficients();
  md += model_section("Set-up before the solve (load and meshing)", "seconds = c0 + c1·T",
                      setup_data(samples), std::vector<double>(setup.begin(), setup.end()));
  return md;
}

std::string cost_model_csv(const std::vector<CostSample>& samples) {
  std::string csv =
      "scene,limit_s,width,height,triangles,supersample,samples_drawn,load_s,mesh_s,solve_s,"
      "gather_s,render_s,predicted_render_s,total_s\n";
  for (const CostSample& s : samples) {
    if (!s.stages.parsed) continue;
    char line[1024];
    std::snprintf(line, sizeof line, "%s,%g,%d,%d,%.0f,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n",
                  s.scene.c_str(), s.limit, s.width, s.height, s.stages.triangles,
                  s.stages.supersample, s.stages.samples_drawn, s.stages.load, s.stages.mesh,
                  s.stages.solve, s.stages.gather, s.stages.render, s.stages.predicted_render,
                  s.stages.total);
    csv += line;
  }
  return csv;
}

}  // namespace radlab
