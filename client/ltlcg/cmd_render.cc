// `ltlcg render`: a map (and optionally a plan) as an SVG picture.
//
//   ltlcg render --map MAP [--plan PLAN.json] [--formula F] [--scale PX_PER_CELL] -o
//   OUT.svg|OUT.png
//
// MAP is any map file core/map/load.h reads; PLAN.json is the output of `ltlcg plan --json` or
// `ltlcg rpc plan --json`. With --formula only the formula's propositions get region overlays
// (otherwise all of the map's). Exit 0 on success, 2 on bad input, 1 if OUT cannot be written.
#include <fstream>
#include <iostream>

#include "absl/strings/ascii.h"
#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "client/render/png_render.h"
#include "client/render/svg_render.h"
#include "core/ltl/parser.h"
#include "core/map/load.h"

namespace ltlcg::cli {
namespace {

int Bad(const std::string& msg) {
  std::cerr
      << "ltlcg render: " << msg
      << "\nusage: ltlcg render --map MAP [--plan PLAN.json] [--formula F] -o OUT.svg|OUT.png\n";
  return kExitBadInput;
}

int RunRender(const std::vector<std::string>& raw) {
  // Args knows only long flags; the conventional short "-o" is spelled "--out" here.
  std::vector<std::string> argv = raw;
  for (auto& a : argv) {
    if (a == "-o") a = "--out";
  }
  auto args = Args::Parse(argv, {"map", "plan", "formula", "out", "scale"});
  if (!args.ok()) return Bad(std::string(args.status().message()));
  const auto map_path = args->Get("map");
  const auto out_path = args->Get("out");
  if (!map_path || !out_path) return Bad("--map and -o (--out) are required");
  auto grid = map::LoadMapFile(*map_path);
  if (!grid.ok()) return Bad(*map_path + ": " + std::string(grid.status().message()));
  render::RenderOptions options;
  auto scale = args->GetDouble("scale", 0);
  if (!scale.ok() || *scale < 0) return Bad("--scale must be a number >= 0");
  options.pixels_per_cell = *scale;
  if (auto f = args->Get("formula")) {
    auto formula = ltl::ParseFormula(*f);
    if (!formula.ok())
      return Bad("cannot parse formula: " + std::string(formula.status().message()));
    options.propositions = formula->Propositions();
    options.title = formula->ToString();
  }
  std::optional<render::PlanOverlay> plan;
  if (auto p = args->Get("plan")) {
    auto text = map::ReadFileBytes(*p, 1 << 28);
    if (!text.ok()) return Bad(*p + ": " + std::string(text.status().message()));
    auto parsed = render::ParsePlanJson(*text);
    if (!parsed.ok()) return Bad(*p + ": " + std::string(parsed.status().message()));
    plan = *std::move(parsed);
  }
  // The picture's format follows the file name: .png is a PNG (no legend), anything else SVG.
  const bool png = out_path->size() >= 4 &&
                   absl::AsciiStrToLower(out_path->substr(out_path->size() - 4)) == ".png";
  auto image = png ? render::RenderPng(*grid, plan ? &*plan : nullptr, options)
                   : render::RenderSvg(*grid, plan ? &*plan : nullptr, options);
  if (!image.ok()) return Bad(std::string(image.status().message()));
  std::ofstream out(*out_path, std::ios::binary | std::ios::trunc);
  out << *image;
  if (!out.flush()) {
    std::cerr << "ltlcg render: cannot write " << *out_path << "\n";
    return kExitFailure;
  }
  std::cerr << "ltlcg render: wrote " << *out_path << "\n";
  return kExitOk;
}

Registration reg(
    "render",
    "map (+ plan) as SVG or PNG: --map MAP [--plan PLAN.json] [--formula F] -o OUT.svg|OUT.png",
    RunRender);

}  // namespace
}  // namespace ltlcg::cli
