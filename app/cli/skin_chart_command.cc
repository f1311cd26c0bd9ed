// `activegaze-cli skin-chart --data Skin_NonSkin.txt --out CHART.yml`: builds the chrominance
// chart (core/vision/skin_colour.h) from the UCI skin set; resources/skin/skin_chart.yml was made
// this way from ../shared/data/skin/Skin_NonSkin.txt.
#include <cstdio>
#include <stdexcept>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "core/vision/skin_colour.h"

namespace ag::cli {

const char kSkinChartUsage[] =
    "skin-chart options:\n"
    "  --data FILE            UCI skin set: 'B G R label' lines (1 = skin, 2 = non-skin)\n"
    "  --out CHART.yml        the chart (OpenCV YAML)\n";

int SkinChartCommand(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"data", "out"}, {});
  const auto data = cl.Value("data"), out = cl.Value("out");
  if (!data || !out) throw std::invalid_argument("skin-chart needs --data FILE --out CHART.yml");
  const SkinChart chart = SkinChart::FromUciFile(*data);
  chart.Save(*out);
  std::fprintf(stderr, "skin chart from %s: %.0f skin samples -> %s\n", data->c_str(),
               chart.SkinSamples(), out->c_str());
  return 0;
}

}  // namespace ag::cli
