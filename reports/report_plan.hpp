// What the validation report shows and where each file goes (paths relative to the report
// directory): a plan per case with its curve comparisons, its simulated curves without
// measurements and its rating trends, each with its plot (drawn into the staging directory here,
// before any page is written); and the order of the tables, worst first.
#pragma once

#include "pipeline/comparison/case_validation.hpp"
#include "pipeline/validation/history_point.hpp"
#include "reports/html_page.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cvs::validation_report {

struct CurvePlan {
  const CurveComparison* curve = nullptr;
  html_page::Plot overlay;
};

struct SimulatedCurvePlan {
  const CurvePlot* curve = nullptr;
  html_page::Plot plot;
};

struct TrendPlan {
  std::string channel;
  const std::vector<HistoryPoint>* points = nullptr;
  html_page::Plot plot;
};

struct CasePlan {
  const CaseValidation* validation = nullptr;
  std::string slug;
  std::string page; // "cases/<slug>.html"
  std::vector<CurvePlan> curves;
  std::vector<SimulatedCurvePlan> simulated_curves; // the case's plots without measurements
  std::vector<TrendPlan> trends;
};

// The plan of every case, its plots drawn under staging/plots/<case>/ (overlay-, trend- and
// curve-<channel>.svg); a plot that cannot be drawn holds the error instead.
std::vector<CasePlan> plan_and_plot(const std::vector<CaseValidation>& cases,
                                    const std::map<std::string, std::vector<HistoryPoint>>& history,
                                    const std::filesystem::path& staging);

// Failed cases, then comparisons that could not be made, then rated ones by rising overall rating:
// the rank of a comparison (1 not made, 2 rated).
int curve_rank(const CurveComparison& curve);

// A case's comparisons, worst first (then by channel).
std::vector<const CurvePlan*> curves_worst_first(const CasePlan& plan);

// How badly a scalar compares: |relative error|, infinite when it could not be compared.
double scalar_badness(const ScalarComparison& scalar);

} // namespace cvs::validation_report
