#include "reports/replicate_overlay.hpp"

#include "reports/gnuplot_plot.hpp"
#include "reports/html_page.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

int append_replicate_layers(const CurveComparison& comparison, int first_index, std::string& data,
                            std::vector<std::string>& clauses) {
  if (comparison.replicates.empty()) return 0;
  // The band, at the mean's finite samples.
  const Signal& mean = comparison.measured;
  const std::size_t samples = std::min({mean.time.size(), mean.values.size(), comparison.spread.size()});
  const std::size_t stride = samples > 2000 ? (samples + 1999) / 2000 : 1;
  for (std::size_t k = 0; k < samples; k += stride) {
    const double t = mean.time[k], m = mean.values[k], s = comparison.spread[k];
    if (std::isfinite(t) && std::isfinite(m) && std::isfinite(s))
      data += gnuplot::number(t * 1e3) + " " + gnuplot::number(m - s) + " " + gnuplot::number(m + s) + "\n";
  }
  data += "\n\n";
  clauses.push_back("data index " + std::to_string(first_index) +
                    " using 1:2:3 with filledcurves fc rgb '#f4b183' fs transparent solid 0.55 noborder "
                    "title 'mean \u00b1 s of " + std::to_string(comparison.replicates.size()) + " tests'");
  int index = first_index + 1;
  for (const ReplicateCurve& replicate : comparison.replicates) {
    gnuplot::append_block(data, gnuplot::decimated(gnuplot::finite_points(replicate.measured, 1e3)));
    clauses.push_back("data index " + std::to_string(index) + " using 1:2 with lines lw 1 lc rgb '#7f7f7f' " +
                      (index == first_index + 1 ? std::string("title 'each test'") : std::string("notitle")));
    ++index;
  }
  return index - first_index;
}

std::string replicate_rating_line(const CurveComparison& comparison) {
  if (comparison.replicates.empty()) return {};
  std::string line = "against the mean; corridor widened by the spread " + html_page::rating(comparison.spread_corridor_rating) + "; each test R =";
  for (std::size_t i = 0; i < comparison.replicates.size(); ++i)
    line += (i ? ", " : " ") + html_page::rating(comparison.replicates[i].score.iso18571.overall);
  return line;
}

std::string measured_title(const CurveComparison& comparison) {
  return comparison.replicates.empty() ? "'measured'" : "'measured (mean)'";
}

std::string time_overlay_key(const CurveComparison& comparison) {
  if (comparison.replicates.empty()) return "set key at screen 0.54, screen 0.91 center top horizontal maxcols 2 noenhanced samplen 3\n";
  return "set label 3 " + gnuplot::string_literal(replicate_rating_line(comparison)) +
         " at screen 0.5, screen 0.909 center noenhanced\n" +
         "set key at screen 0.54, screen 0.895 center top horizontal maxcols 3 noenhanced samplen 3\n";
}

} // namespace cvs
