#include "figures_write.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "clogbox/file_io.h"
#include "clogbox/number_format.h"
#include "clogbox/render/panels.h"
#include "clogbox/render/plot.h"
#include "clogbox/render/svg.h"
#include "figures_data.h"
#include "figures_montage.h"
#include "offscreen/offscreen_render.h"

namespace clogbox::cli {

namespace {

std::vector<std::string> figure_notes(const FigureJob& job) {
  std::vector<std::string> notes;
  if (!job.settings.note.empty()) notes.push_back(job.settings.note);
  for (const auto& n : job.notes) notes.push_back(n);
  return notes;
}

void add_notes(render::Plot& plot, const std::vector<std::string>& notes) {
  for (const auto& n : notes) plot.annotations.push_back(n);
}

// Where the axes and legends of a figure are, for tests and tools that read the pictures.
nlohmann::json rect(const render::PixelRect& r) { return {r.x0, r.y0, r.x1, r.y1}; }
nlohmann::json layout_json(const std::vector<render::PlotLayout>& panels, int w, int h) {
  nlohmann::json j = {{"width", w}, {"height", h}, {"panels", nlohmann::json::array()}};
  for (const auto& p : panels) {
    nlohmann::json legend = nullptr;
    if (!p.legend.empty()) {
      render::PixelRect box = p.legend.front().box;
      for (const auto& e : p.legend) {
        box.x0 = std::min(box.x0, e.box.x0);
        box.y0 = std::min(box.y0, e.box.y0);
        box.x1 = std::max(box.x1, e.box.x1);
        box.y1 = std::max(box.y1, e.box.y1);
      }
      legend = rect(box);
    }
    j["panels"].push_back({{"axes", rect(p.axes)}, {"legend", legend}, {"warnings", p.warnings}});
  }
  return j;
}

// `stem` + ".png" drawn off-screen, or + ".svg" from the same draw list.
void save(const render::DrawList& list, int w, int h, const FigureSizes& sizes,
          const std::string& stem, FiguresWritten& out) {
  const std::string path = stem + (sizes.svg ? ".svg" : ".png");
  if (sizes.svg)
    render::write_svg(list, w, h, path);
  else
    render::write_png(offscreen::render_offscreen(list, w, h, sizes.supersample), path);
  out.files.push_back(path);
}

std::string picture_name(const FigureJob& job, const std::string& stem) {
  return stem + (job.sizes.svg ? ".svg" : ".png");
}

void write_figure2(const FigureJob& job, FiguresWritten& out, nlohmann::json& layouts) {
  const Figure2Data data = figure2_data(job.records, job.settings.figure2_aperture);
  write_file_atomically(job.dir + "/figure2.csv", figure2_csv(data));
  out.files.push_back(job.dir + "/figure2.csv");
  if (data.aperture != job.settings.figure2_aperture)
    out.warnings.push_back(
        "figure 2: no runs at D = " + format_double(job.settings.figure2_aperture) +
        "; drawn at D = " + format_double(data.aperture) + ", the nearest in the sweep");
  render::Plot plot = render::figure2_plot(data.shapes, data.aperture);
  add_notes(plot, figure_notes(job));
  const auto& s = job.sizes;
  render::DrawList list;
  const render::PlotLayout layout = render::layout_plot_into(
      plot, render::PixelRect{0, 0, float(s.figure2_width), float(s.figure2_height)},
      render::default_plot_style(s.figure2_width, s.figure2_height), list);
  layouts[picture_name(job, "figure2")] = layout_json({layout}, s.figure2_width, s.figure2_height);
  save(list, s.figure2_width, s.figure2_height, s, job.dir + "/figure2", out);
}

void write_figure3(const FigureJob& job, FiguresWritten& out, nlohmann::json& layouts) {
  const auto groups = journal_statistics(job.records, job.settings.ns);
  const auto sweeps = figure3_data(groups);
  write_file_atomically(job.dir + "/figure3.csv", figure3_csv(sweeps, job.settings.ns));
  out.files.push_back(job.dir + "/figure3.csv");
  render::Figure fig = render::figure3(sweeps, job.settings.ns);
  // The notes go under the first panel's title only: once is enough on one picture.
  if (!fig.panels.empty()) add_notes(fig.panels.front(), figure_notes(job));
  const auto& s = job.sizes;
  const render::FigureLayout layout =
      render::layout_figure_detailed(fig, s.figure3_width, s.figure3_height);
  layouts[picture_name(job, "figure3")] =
      layout_json(layout.panels, s.figure3_width, s.figure3_height);
  save(layout.draw, s.figure3_width, s.figure3_height, s, job.dir + "/figure3", out);
}

void write_montage(const FigureJob& job, FiguresWritten& out) {
  if (!job.manifest) {
    out.warnings.push_back("figure 1 montage: no batch.json, so no configuration to replay runs");
    return;
  }
  std::vector<Shape> shapes;
  try {
    shapes = parse_shape_list(job.settings.montage_shapes);
  } catch (const std::invalid_argument& e) {
    out.warnings.push_back(std::string("figure 1 montage: montage_shapes: ") + e.what());
    return;
  }
  const double aperture = nearest_aperture(job.records, job.settings.montage_aperture);
  const auto chosen = choose_montage_runs(job.records, shapes, job.settings.montage_aperture);
  std::string missing;  // the montage shapes with no clog to show, by name
  for (Shape shape : shapes) {
    bool found = false;
    for (const auto& c : chosen) found |= c.shape == shape;
    if (!found) missing += (missing.empty() ? "" : ", ") + shape_name(shape);
  }
  if (!missing.empty())
    out.warnings.push_back("figure 1 montage: no clog at D = " + format_double(aperture) + " for " +
                           missing + "; left out");
  if (chosen.empty()) return;
  if (job.log) {
    std::fprintf(job.log, "figure 1 montage: replaying %zu clog%s from %s seed%s\n", chosen.size(),
                 chosen.size() == 1 ? "" : "s", chosen.size() == 1 ? "its" : "their",
                 chosen.size() == 1 ? "" : "s");
    std::fflush(job.log);
  }
  const auto montage = build_montage(job.manifest->config, chosen);
  std::vector<render::Panel> panels;
  for (const auto& m : montage) {
    if (!m.replay_matches)
      out.warnings.push_back("figure 1 montage: the replay of " + shape_name(m.record.shape) +
                             " run " + std::to_string(m.record.run) +
                             " did not end as its journal line (another binary?)");
    panels.push_back(m.panel);
  }
  const auto& s = job.sizes;
  render::PanelLayout layout;
  layout.margin_px = 44;  // room for the caption under the panels
  render::DrawList list =
      render::build_panels(panels, s.montage_width, s.montage_height, render::Style{}, layout);
  std::string caption = "clogs of the sweep at D = " + format_double(aperture) + " d";
  for (const auto& n : figure_notes(job)) caption += "; " + n;
  list.set_tag("caption");
  list.text({{s.montage_width / 2.0f, s.montage_height - 14.0f},
             caption,
             20,
             render::Color{0.1f, 0.1f, 0.1f, 1},
             render::TextAnchor::kCenter,
             false});
  save(list, s.montage_width, s.montage_height, s, job.dir + "/figure1_montage", out);
}

}  // namespace

FiguresWritten write_figures(const FigureJob& job) {
  FiguresWritten out;
  if (job.records.empty()) {
    out.warnings.push_back("no runs in the journals: no figures");
    return out;
  }
  nlohmann::json layouts = nlohmann::json::object();
  write_figure2(job, out, layouts);
  write_figure3(job, out, layouts);
  write_montage(job, out);
  write_file_atomically(job.dir + "/figures_layout.json", layouts.dump(2) + "\n");
  out.files.push_back(job.dir + "/figures_layout.json");
  return out;
}

}  // namespace clogbox::cli
