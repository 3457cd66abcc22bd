#include "reports/report_plan.hpp"

#include "reports/gnuplot_plot.hpp"
#include "reports/report_format.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace cvs::validation_report {

namespace fs = std::filesystem;

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

bool has_finite_sample(const Signal& signal) {
  const std::size_t count = std::min(signal.time.size(), signal.values.size());
  for (std::size_t k = 0; k < count; ++k)
    if (std::isfinite(signal.time[k]) && std::isfinite(signal.values[k])) return true;
  return false;
}

} // namespace

std::vector<CasePlan> plan_and_plot(const std::vector<CaseValidation>& cases,
                                    const std::map<std::string, std::vector<HistoryPoint>>& history,
                                    const fs::path& staging) {
  std::vector<CasePlan> plans;
  gnuplot::SvgBatch batch; // one gnuplot run for the report's plots
  UniqueNames case_names;
  for (const CaseValidation& validation : cases) {
    CasePlan plan;
    plan.validation = &validation;
    plan.slug = case_names.take(validation.case_name);
    plan.page = "cases/" + plan.slug + ".html";
    const std::string plot_directory = "plots/" + plan.slug;
    UniqueNames channel_names;
    std::set<std::string> trend_channels;
    for (const CurveComparison& curve : validation.curves) {
      CurvePlan curve_plan;
      curve_plan.curve = &curve;
      const std::string channel_slug = channel_names.take(curve.channel);
      if (has_finite_sample(curve.measured) || has_finite_sample(curve.simulated)) {
        fs::create_directories(staging / plot_directory);
        curve_plan.overlay = draw(staging, plot_directory + "/overlay-" + channel_slug + ".svg",
                                  [&](const fs::path& svg) { plot_overlay_svg(curve, svg); });
      } else {
        curve_plan.overlay.error = "no samples to plot";
      }
      plan.curves.push_back(std::move(curve_plan));

      if (!trend_channels.insert(curve.channel).second) continue; // one trend per channel
      const auto found = history.find(history_key(validation.case_name, curve.channel));
      if (found == history.end() || found->second.size() < 2) continue;
      TrendPlan trend;
      trend.channel = curve.channel;
      trend.points = &found->second;
      fs::create_directories(staging / plot_directory);
      trend.plot = draw(staging, plot_directory + "/trend-" + channel_slug + ".svg", [&](const fs::path& svg) {
        plot_trend_svg(found->second, history_key(validation.case_name, curve.channel), svg);
      });
      plan.trends.push_back(std::move(trend));
    }
    // The simulated curves without measurements; one whose channel is missing shows its error.
    UniqueNames curve_names;
    for (const CurvePlot& curve : validation.plots) {
      SimulatedCurvePlan curve_plan;
      curve_plan.curve = &curve;
      const std::string curve_slug = curve_names.take(curve.against.empty() ? curve.channel
                                                                            : curve.channel + "-against-" + curve.against);
      if (!curve.error.empty()) {
        curve_plan.plot.error = curve.error;
      } else {
        fs::create_directories(staging / plot_directory);
        curve_plan.plot = draw(staging, plot_directory + "/curve-" + curve_slug + ".svg",
                               [&](const fs::path& svg) { plot_curve_svg(curve, svg); });
      }
      plan.simulated_curves.push_back(std::move(curve_plan));
    }
    plans.push_back(std::move(plan));
  }
  const auto failures = batch.finish();
  for (CasePlan& plan : plans) {
    for (CurvePlan& curve : plan.curves) take_failure(curve.overlay, staging, failures);
    for (TrendPlan& trend : plan.trends) take_failure(trend.plot, staging, failures);
    for (SimulatedCurvePlan& curve : plan.simulated_curves) take_failure(curve.plot, staging, failures);
  }
  return plans;
}

int curve_rank(const CurveComparison& curve) { return rated(curve) ? 2 : 1; }

std::vector<const CurvePlan*> curves_worst_first(const CasePlan& plan) {
  std::vector<const CurvePlan*> order;
  for (const CurvePlan& curve : plan.curves) order.push_back(&curve);
  std::stable_sort(order.begin(), order.end(), [](const CurvePlan* a, const CurvePlan* b) {
    const int rank_a = curve_rank(*a->curve), rank_b = curve_rank(*b->curve);
    if (rank_a != rank_b) return rank_a < rank_b;
    if (rank_a == 2 && a->curve->score.iso18571.overall != b->curve->score.iso18571.overall)
      return a->curve->score.iso18571.overall < b->curve->score.iso18571.overall;
    return a->curve->channel < b->curve->channel;
  });
  return order;
}

double scalar_badness(const ScalarComparison& scalar) {
  if (!scalar.error.empty() || !std::isfinite(scalar.relative_error)) return INFINITY;
  return std::abs(scalar.relative_error);
}

} // namespace cvs::validation_report
