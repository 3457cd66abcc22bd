#include "reports/diagnosis_plan.hpp"

#include "reports/diagnosis_plots.hpp"
#include "reports/gnuplot_plot.hpp"

#include <utility>

namespace cvs::diagnosis_report {

namespace fs = std::filesystem;

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

bool has_samples(const Signal& signal) { return !gnuplot::finite_points(signal, 1.0).empty(); }

} // namespace

const CandidateDiagnosis* best_candidate(const Diagnosis& diagnosis) {
  if (diagnosis.searches.empty() || diagnosis.searches.front().candidates.empty()) return nullptr;
  const CandidateDiagnosis& best = diagnosis.searches.front().candidates.front();
  return best.error.empty() ? &best : nullptr;
}

std::string candidate_name(const CandidateDiagnosis& candidate) {
  return or_dash(candidate.effect) + " on " + or_dash(candidate.on);
}

std::vector<ChannelPlan> plan_and_plot(const Diagnosis& diagnosis, const fs::path& staging) {
  std::vector<ChannelPlan> plans;
  gnuplot::SvgBatch batch; // one gnuplot run for the page's plots
  const CandidateDiagnosis* best = best_candidate(diagnosis);
  const std::string label = best ? "best candidate: " + candidate_name(*best) : std::string();
  UniqueNames names;
  for (std::size_t c = 0; c < diagnosis.channels.size(); ++c) {
    const ChannelDiagnosis& channel = diagnosis.channels[c];
    ChannelPlan plan;
    plan.channel = &channel;
    if (best && c < best->simulated.size() && has_samples(best->simulated[c])) {
      plan.candidate = &best->simulated[c];
      if (c < best->residuals.size() && !best->residuals[c].curve.time.empty())
        plan.candidate_residual = &best->residuals[c];
      for (const ChannelChange& change : best->channels)
        if (change.channel == channel.name) plan.candidate_rating = change.rating_after;
    }
    const std::string slug = names.take(channel.name);

    plan.overlay = draw(staging, "plots/overlay-" + slug + ".svg", [&](const fs::path& svg) {
      plot_overlay(channel, {plan.candidate, label}, plan.candidate_rating, svg);
    });
    if (channel.residual.curve.time.empty()) {
      plan.residual.error = plan.spectrum.error = "the measured and simulated curves share no samples";
    } else {
      plan.residual = draw(staging, "plots/residual-" + slug + ".svg", [&](const fs::path& svg) {
        plot_residual(channel, plan.candidate_residual, label, svg);
      });
      plan.spectrum = draw(staging, "plots/spectrum-" + slug + ".svg", [&](const fs::path& svg) {
        plot_spectrum(channel, plan.candidate_residual, label, svg);
      });
    }
    plans.push_back(std::move(plan));
  }
  const auto failures = batch.finish();
  for (ChannelPlan& plan : plans)
    for (Plot* plot : {&plan.overlay, &plan.residual, &plan.spectrum}) take_failure(*plot, staging, failures);
  return plans;
}

} // namespace cvs::diagnosis_report
