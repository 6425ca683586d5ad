// The picture of --advise: success rate against average distance driven, one point per setting
// (colour by kind: paper set, surrogate, sweep), the Pareto front joined and labelled.
#include <algorithm>

#include "swarm/experiment/advise.hpp"
#include "swarm/plot/svg.hpp"

namespace swarm::experiment {

void save_advice_svg(const std::vector<AdviceRow>& rows, const std::string& title,
                     const std::filesystem::path& file) {
  constexpr double kW = 760, kH = 480, kLeft = 70, kRight = 200, kTop = 40, kBottom = 60;
  double max_m = 1.0;
  for (const auto& r : rows) max_m = std::max(max_m, r.summary.avg_total_distance_mm / 1000.0);
  // The axis ends on the first tick at or beyond the farthest point (a last tick inside the range
  // left the farthest points drawn over the legend).
  const double x_hi = plot::nice_range(0.0, max_m * 1.05, 6).hi;
  const auto px = [&](double metres) { return kLeft + metres / x_hi * (kW - kLeft - kRight); };
  const auto py = [&](double rate) { return kH - kBottom - rate * (kH - kTop - kBottom); };
  plot::SvgDocument doc(kW, kH);
  doc.rect(0, 0, kW, kH, "#ffffff");
  doc.text(kW / 2, 22, title, 14, "middle");
  for (double t : plot::nice_ticks(0.0, x_hi, 6)) {
    doc.line(px(t), py(0), px(t), py(1), "#dddddd");
    doc.text(px(t), py(0) + 16, plot::number_text(t, 0), 11, "middle");
  }
  for (int i = 0; i <= 10; ++i) {
    doc.line(px(0), py(i / 10.0), px(x_hi), py(i / 10.0), "#dddddd");
    doc.text(px(0) - 6, py(i / 10.0) + 4, std::to_string(i * 10) + " %", 11, "end");
  }
  doc.text((px(0) + px(x_hi)) / 2, kH - 18, "average distance driven, all robots (m)", 12,
           "middle");
  doc.text(18, (py(0) + py(1)) / 2, "runs within tolerance of the maximum", 12, "middle", -90);
  const char* kinds[] = {"set", "surrogate", "sweep"};
  std::vector<Eigen::Vector2d> front;
  for (const auto& r : rows) {
    const double x = px(r.summary.avg_total_distance_mm / 1000.0), y = py(r.summary.success_rate);
    std::size_t kind = r.candidate.name.rfind("set", 0) == 0 ? 0
                       : r.candidate.name == "surrogate"     ? 1
                                                             : 2;
    doc.line(x, py(r.ci_low), x, py(r.ci_high), plot::series_colour(kind).hex(), 1.0);
    doc.circle(x, y, r.pareto ? 5 : 3.5, plot::series_colour(kind).hex(),
               r.pareto ? "#000" : "none");
    if (r.pareto) {
      front.emplace_back(x, y);
      doc.text(x + 7, y - 6, r.candidate.label, 10);
    }
  }
  std::sort(front.begin(), front.end(), [](auto& a, auto& b) { return a.x() < b.x(); });
  if (front.size() >= 2) doc.polyline(front, "#000000", 1.0);
  for (std::size_t k = 0; k < 3; ++k) {
    const double y = kTop + 20 + 18 * static_cast<double>(k);
    doc.circle(kW - kRight + 30, y - 4, 4, plot::series_colour(k).hex());
    doc.text(kW - kRight + 40, y, k == 0 ? "paper set" : kinds[k], 11);
  }
  doc.text(kW - kRight + 22, kTop + 20 + 18 * 3, "ringed: Pareto front", 11);
  doc.text(kW - kRight + 22, kTop + 20 + 18 * 4, "bars: 95 % interval", 11);
  doc.save(file);
}

}  // namespace swarm::experiment
