#include "client/render/svg_render.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "client/render/colours.h"
#include "core/map/labels.h"
#include "nlohmann/json.hpp"

namespace ltlcg::render {
namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

}  // namespace

absl::StatusOr<ResolvedOverlay> ResolveOverlay(const map::SemanticGrid& grid,
                                               const PlanOverlay* plan,
                                               const RenderOptions& options) {
  auto labels = map::ComputeLabels(grid);
  if (!labels.ok()) return labels.status();
  ResolvedOverlay out{*std::move(labels), options.propositions, {}};
  if (out.propositions.empty()) out.propositions = out.labels.propositions;
  for (const auto& p : out.propositions) {
    auto it = std::find(out.labels.propositions.begin(), out.labels.propositions.end(), p);
    if (it == out.labels.propositions.end()) {
      return absl::InvalidArgumentError(absl::StrCat("proposition '", p, "' is not in the map"));
    }
    out.prop_index.push_back(static_cast<std::uint32_t>(it - out.labels.propositions.begin()));
  }
  if (plan != nullptr) {
    for (const auto& c : plan->cells) {
      if (!grid.InBounds(c)) {
        return absl::InvalidArgumentError(absl::StrCat("plan cell (", c.col, ",", c.row,
                                                       ") is outside the ", grid.width(), "x",
                                                       grid.height(), " map"));
      }
    }
  }
  return out;
}

double PixelsPerCell(const map::SemanticGrid& grid, const RenderOptions& options) {
  return options.pixels_per_cell > 0
             ? options.pixels_per_cell
             : std::clamp(900.0 / std::max(grid.width(), grid.height()), 0.05, 40.0);
}

absl::StatusOr<std::string> RenderSvg(const map::SemanticGrid& grid, const PlanOverlay* plan,
                                      const RenderOptions& options) {
  const int w = grid.width(), h = grid.height();
  const double px = PixelsPerCell(grid, options);
  auto overlay = ResolveOverlay(grid, plan, options);
  if (!overlay.ok()) return overlay.status();
  const map::LabelMap* labels = &overlay->labels;
  const std::vector<std::string>& props = overlay->propositions;
  const std::vector<std::uint32_t>& prop_index = overlay->prop_index;

  std::map<std::int32_t, std::string> colour;
  for (std::size_t i = 0; i < grid.classes().size(); ++i) {
    colour[grid.classes()[i].id] = Hex(ClassColour(grid.classes()[i], i));
  }
  const double map_w = w * px, map_h = h * px;
  const double legend_w = 220;
  const double rows = static_cast<double>(grid.classes().size() + props.size() + 4);
  const double total_h = std::max(map_h, rows * 18 + 30);
  std::string svg = absl::StrFormat(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "viewBox=\"0 0 %.3f %.3f\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%%\" height=\"100%%\" fill=\"#f8f8f8\"/>\n",
      map_w + legend_w, total_h, map_w + legend_w, total_h);
  // Cell (col,row) occupies x in [col, col+1) px, y in [h-row-1, h-row) px.
  auto sx = [&](double col) { return col * px; };
  auto sy = [&](double row) { return (h - row) * px; };
  auto wx = [&](double x) { return (x - grid.origin_x()) / grid.resolution() * px; };
  auto wy = [&](double y) { return (h - (y - grid.origin_y()) / grid.resolution()) * px; };

  svg += "<g id=\"classes\" shape-rendering=\"crispEdges\">\n";
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w;) {
      const std::int32_t id = grid.ClassIdAt({c, r});
      int end = c + 1;
      while (end < w && grid.ClassIdAt({end, r}) == id) ++end;
      absl::StrAppendFormat(&svg,
                            "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\" "
                            "fill=\"%s\"/>\n",
                            sx(c), sy(r + 1), (end - c) * px, px, colour[id]);
      c = end;
    }
  }
  svg += "</g>\n";

  // Proposition regions: translucent runs of cells where the proposition holds.
  for (std::size_t k = 0; k < props.size(); ++k) {
    const std::string col = Hex(PaletteColour(k + 3));
    absl::StrAppendFormat(&svg,
                          "<g id=\"prop-%s\" fill=\"%s\" fill-opacity=\"0.3\" stroke=\"%s\" "
                          "stroke-width=\"%.3f\" stroke-opacity=\"0.8\">\n",
                          Escape(props[k]), col, col, std::max(0.5, px * 0.06));
    auto holds = [&](int c, int r) {
      const auto& set = labels->label_sets[labels->cell_label[grid.Index({c, r})]];
      return std::binary_search(set.begin(), set.end(), prop_index[k]);
    };
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w;) {
        if (!holds(c, r)) {
          ++c;
          continue;
        }
        int end = c + 1;
        while (end < w && holds(end, r)) ++end;
        absl::StrAppendFormat(&svg,
                              "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\"/>\n",
                              sx(c), sy(r + 1), (end - c) * px, px);
        c = end;
      }
    }
    svg += "</g>\n";
  }

  if (plan != nullptr && !plan->cells.empty()) {
    svg +=
        "<polyline id=\"path\" fill=\"none\" stroke=\"#1f1f1f\" stroke-opacity=\"0.5\" "
        "stroke-dasharray=\"4 3\" stroke-width=\"1.5\" points=\"";
    for (const auto& c : plan->cells) {
      absl::StrAppendFormat(&svg, "%.3f,%.3f ", sx(c.col + 0.5), sy(c.row + 0.5));
    }
    svg += "\"/>\n";
  }
  if (plan != nullptr && !plan->waypoints.empty()) {
    svg +=
        "<polyline id=\"waypoints\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2.5\" "
        "points=\"";
    for (const auto& p : plan->waypoints)
      absl::StrAppendFormat(&svg, "%.3f,%.3f ", wx(p[0]), wy(p[1]));
    svg += "\"/>\n";
    for (const auto& p : plan->waypoints) {
      absl::StrAppendFormat(&svg, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"3\" fill=\"#d62728\"/>\n",
                            wx(p[0]), wy(p[1]));
    }
  }
  if (plan != nullptr && (!plan->cells.empty() || !plan->waypoints.empty())) {
    auto at = [&](bool first) -> std::array<double, 2> {
      if (!plan->waypoints.empty()) {
        const auto& p = first ? plan->waypoints.front() : plan->waypoints.back();
        return {wx(p[0]), wy(p[1])};
      }
      const auto& c = first ? plan->cells.front() : plan->cells.back();
      return {sx(c.col + 0.5), sy(c.row + 0.5)};
    };
    const auto s = at(true), g = at(false);
    absl::StrAppendFormat(&svg,
                          "<circle id=\"start\" cx=\"%.3f\" cy=\"%.3f\" r=\"7\" fill=\"#2ca02c\" "
                          "stroke=\"black\"/>\n<circle id=\"goal\" cx=\"%.3f\" cy=\"%.3f\" "
                          "r=\"7\" fill=\"#d62728\" stroke=\"black\"/>\n",
                          s[0], s[1], g[0], g[1]);
  }

  // Legend.
  double y = 20;
  const double lx = map_w + 12;
  if (!options.title.empty()) {
    absl::StrAppendFormat(&svg, "<text x=\"%.1f\" y=\"%.1f\" font-weight=\"bold\">%s</text>\n", lx,
                          y, Escape(options.title));
    y += 20;
  }
  svg +=
      absl::StrFormat("<text x=\"%.1f\" y=\"%.1f\" font-weight=\"bold\">classes</text>\n", lx, y);
  y += 18;
  for (const auto& c : grid.classes()) {
    absl::StrAppendFormat(&svg,
                          "<rect x=\"%.1f\" y=\"%.1f\" width=\"12\" height=\"12\" fill=\"%s\" "
                          "stroke=\"black\"/><text x=\"%.1f\" y=\"%.1f\">%s%s</text>\n",
                          lx, y - 10, colour[c.id], lx + 18, y, Escape(c.name),
                          c.traversable ? "" : " (blocked)");
    y += 18;
  }
  svg += absl::StrFormat("<text x=\"%.1f\" y=\"%.1f\" font-weight=\"bold\">propositions</text>\n",
                         lx, y);
  y += 18;
  for (std::size_t k = 0; k < props.size(); ++k) {
    absl::StrAppendFormat(&svg,
                          "<rect x=\"%.1f\" y=\"%.1f\" width=\"12\" height=\"12\" fill=\"%s\" "
                          "fill-opacity=\"0.3\" stroke=\"%s\"/><text x=\"%.1f\" "
                          "y=\"%.1f\">%s</text>\n",
                          lx, y - 10, Hex(PaletteColour(k + 3)), Hex(PaletteColour(k + 3)), lx + 18,
                          y, Escape(props[k]));
    y += 18;
  }
  svg += "</svg>\n";
  return svg;
}

absl::StatusOr<PlanOverlay> ParsePlanJson(const std::string& text) {
  auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    return absl::InvalidArgumentError("plan: not a JSON object");
  }
  if (j.contains("status") && j["status"] != "OK") {
    return absl::InvalidArgumentError(absl::StrCat(
        "plan status is ", j["status"].dump(),
        j.contains("diagnosis") ? absl::StrCat(": ", j["diagnosis"].dump()) : std::string()));
  }
  PlanOverlay out;
  auto pairs = [&](const char* key, auto&& add) -> absl::Status {
    if (!j.contains(key)) return absl::OkStatus();
    const auto& a = j[key];
    if (!a.is_array())
      return absl::InvalidArgumentError(absl::StrCat("plan: \"", key, "\" is not an array"));
    for (const auto& e : a) {
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number()) {
        return absl::InvalidArgumentError(
            absl::StrCat("plan: \"", key, "\" entries must be [a, b] number pairs"));
      }
      add(e);
    }
    return absl::OkStatus();
  };
  if (auto s = pairs("cells",
                     [&](const nlohmann::json& e) {
                       if (!e[0].is_number_integer() || !e[1].is_number_integer()) return;
                       out.cells.push_back({e[0].get<std::int32_t>(), e[1].get<std::int32_t>()});
                     });
      !s.ok()) {
    return s;
  }
  if (auto s = pairs("waypoints",
                     [&](const nlohmann::json& e) {
                       out.waypoints.push_back({e[0].get<double>(), e[1].get<double>()});
                     });
      !s.ok()) {
    return s;
  }
  if (out.cells.empty() && out.waypoints.empty()) {
    return absl::InvalidArgumentError("plan: no \"cells\" and no \"waypoints\"");
  }
  return out;
}

}  // namespace ltlcg::render
