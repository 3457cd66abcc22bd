#include "reports/study_page.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "reports/gnuplot_plot.hpp"
#include "reports/html_page.hpp"
#include "reports/text_escape.hpp"
#include "reports/text_file.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace cvs {

namespace fs = std::filesystem;

namespace {

using html_page::Plot;

constexpr const char* study_manifest_name = ".cvs-study-page";

// One output against one input, a point per run that gave it.
void plot_scatter(const StudyResults& results, std::size_t output, std::size_t input, const fs::path& svg_file) {
  std::string data;
  std::size_t points = 0;
  for (const StudyRun& run : results.runs)
    if (std::isfinite(run.outputs[output]) && std::isfinite(run.inputs[input])) {
      data += gnuplot::number(run.inputs[input]) + " " + gnuplot::number(run.outputs[output]) + "\n";
      ++points;
    }
  if (points == 0) throw std::invalid_argument("no run gave " + results.output_labels[output]);
  std::ostringstream s;
  s << "set title " << gnuplot::string_literal(results.output_labels[output] + " against " + results.input_names[input])
    << " noenhanced\n"
    << "set xlabel " << gnuplot::string_literal(results.input_names[input]) << " noenhanced\n"
    << "set ylabel " << gnuplot::string_literal(results.output_labels[output]) << " noenhanced\n"
    << "set grid lc rgb '#d0d0d0'\nunset key\n"
    << "plot data using 1:2 with points pt 7 ps 0.4 lc rgb '#1f5fa8'\n";
  gnuplot::render_svg(svg_file, data, s.str(), {420, "cvs-study-plot-", "study plot"});
}

std::string index_cell(const SensitivityIndex& index) {
  return html_page::td_num(html_page::format("%.3f", index.value) + " [" + html_page::format("%.3f", index.low) + ", " +
                           html_page::format("%.3f", index.high) + "]");
}

std::string page(const Study& study, const StudyResults& results, const std::vector<std::vector<Plot>>& plots) {
  std::string html = html_page::page_start("Study " + results.study, html_page::table_style);
  html += "<h1>Study " + html_escape(results.study) + "</h1>\n";
  if (!study.description.empty()) html += "<p>" + html_escape(study.description) + "</p>\n";
  html += "<table class=\"keys\">\n";
  html += html_page::key_row("Case", html_page::mono(results.case_file));
  html += html_page::key_row("Runs", html_escape(std::to_string(results.runs.size()) + " (" + std::to_string(results.failed_runs) +
                                                  " failed, " + std::to_string(results.resumed_runs) + " resumed)"));
  html += html_page::key_row("Wall time", html_escape(html_page::format("%.1f s", results.wall_seconds)));
  html += "</table>\n<h2>Inputs</h2>\n<table>\n" + html_page::header_row({"input", "JSON pointer", "distribution"});
  for (const StudyInput& input : study.inputs) {
    std::string distribution;
    switch (input.distribution) {
      case StudyInput::Distribution::uniform:
        distribution = "uniform on [" + gnuplot::number(input.low) + ", " + gnuplot::number(input.high) + "]";
        break;
      case StudyInput::Distribution::normal:
        distribution = "normal, mean " + gnuplot::number(input.mean) + ", sd " + gnuplot::number(input.sd);
        break;
      case StudyInput::Distribution::levels:
        distribution = std::to_string(input.levels.size()) + " levels";
        break;
    }
    html += "<tr>" + html_page::td(html_escape(input.name)) + html_page::td(html_page::mono(input.pointer)) +
            html_page::td(html_escape(distribution)) + "</tr>\n";
  }
  html += "</table>\n";
  for (std::size_t o = 0; o < results.output_labels.size(); ++o) {
    html += "<h2>" + html_escape(results.output_labels[o]) + "</h2>\n";
    if (o < results.indices.size()) {
      if (results.indices[o]) {
        const SobolIndices& indices = *results.indices[o];
        html += "<p>Sobol indices with 95 % bootstrap intervals (variance " + html_escape(html_page::format("%.4g", indices.variance)) +
                ", " + std::to_string(indices.rows_used) + " rows): the first order is the share of the output's variance the " +
                "input causes alone, the total adds its interactions.</p>\n<table>\n" +
                html_page::header_row({"input", "first order", "total"});
        for (std::size_t i = 0; i < results.input_names.size(); ++i)
          html += "<tr>" + html_page::td(html_escape(results.input_names[i])) + index_cell(indices.first_order[i]) +
                  index_cell(indices.total[i]) + "</tr>\n";
        html += "</table>\n";
      } else {
        html += "<p>No Sobol indices: " + html_escape(results.index_errors[o]) + "</p>\n";
      }
    }
    if (o < results.effects.size()) {
      if (results.effects[o]) {
        const ElementaryEffects& effects = *results.effects[o];
        html += "<p>Morris elementary effects: the output's change across each input's range, one input moved at a time; "
                "&mu;* (the mean of their sizes, with its 95 % bootstrap interval) ranks how much an input matters, "
                "&sigma; large against &mu;* says it acts nonlinearly or with the others.</p>\n<table>\n" +
                html_page::header_row({"input", "&mu;", "&mu;*", "&sigma;", "effects"});
        for (std::size_t i = 0; i < results.input_names.size(); ++i)
          html += "<tr>" + html_page::td(html_escape(results.input_names[i])) + html_page::td(html_page::format("%.4g", effects.mean[i])) +
                  html_page::td_num(html_page::format("%.4g", effects.mean_absolute[i].value) + " [" +
                                    html_page::format("%.4g", effects.mean_absolute[i].low) + ", " +
                                    html_page::format("%.4g", effects.mean_absolute[i].high) + "]") +
                  html_page::td(html_page::format("%.4g", effects.standard_deviation[i])) +
                  html_page::td(std::to_string(effects.effects_used[i])) + "</tr>\n";
        html += "</table>\n";
      } else {
        html += "<p>No elementary effects: " + html_escape(results.index_errors[o]) + "</p>\n";
      }
    }
    for (std::size_t i = 0; i < results.input_names.size(); ++i) {
      const Plot& plot = plots[o][i];
      html += plot.file.empty() ? "<p class=\"error\">" + html_escape(plot.error) + "</p>\n"
                                : "<img src=\"" + html_escape(plot.file) + "\" alt=\"" +
                                      html_escape(results.output_labels[o] + " against " + results.input_names[i]) + "\">\n";
    }
  }
  html += html_page::page_end();
  return html;
}

bool removable_study_entry(const std::string& entry) { return entry == "index.html" || entry.rfind("plots/scatter-", 0) == 0; }

} // namespace

void write_study_page(const Study& study, const StudyResults& results, const fs::path& directory) {
  fs::create_directories(directory);
  TemporaryDirectory staging(directory, ".cvs-study-staging-");
  fs::create_directories(staging.path() / "plots");
  std::vector<std::vector<Plot>> plots(results.output_labels.size());
  std::vector<std::string> files;
  {
    gnuplot::SvgBatch batch;
    html_page::UniqueNames names;
    for (std::size_t o = 0; o < results.output_labels.size(); ++o)
      for (std::size_t i = 0; i < results.input_names.size(); ++i) {
        const std::string file =
            "plots/scatter-" + names.take(html_page::slug_of(results.output_labels[o] + "-" + results.input_names[i])) + ".svg";
        plots[o].push_back(html_page::draw(staging.path(), file, [&](const fs::path& svg) { plot_scatter(results, o, i, svg); }));
      }
    const auto failures = batch.finish();
    for (auto& row : plots)
      for (Plot& plot : row) {
        html_page::take_failure(plot, staging.path(), failures);
        if (!plot.file.empty()) files.push_back(plot.file);
      }
  }
  write_text_file(staging.path() / "index.html", page(study, results, plots), "write_study_page");
  files.push_back("index.html");
  html_page::publish(staging.path(), directory, files, study_manifest_name,
                     "# files of the last CVS study page (write_study_page); do not edit", removable_study_entry);
}

} // namespace cvs
