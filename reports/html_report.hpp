// The validation report: static HTML pages over the CaseValidation of every case, with gnuplot
// SVG overlays of the compared curves and trend plots of their rating history.
//
// Layout under report_directory:
//   index.html               summary of every case and compared channel, worst first; scalars; cases;
//                            links to the diagnosis pages (outside the report)
//   cases/<case>.html        one page per case: status, curves with overlays and metrics, simulated
//                            curves without measurements, scalars, injury criteria, rating history,
//                            warnings, provenance
//   plots/<case>/overlay-<channel>.svg   measured vs simulated with corridors, and the residual
//                                        (or against the channel the case names, and over time)
//   plots/<case>/curve-<channel>[-against-<abscissa>].svg   a simulated curve the case plots
//                                        without measurements (CaseValidation::plots)
//   plots/<case>/trend-<channel>.svg     the rating over code versions (history of >= 2 points)
//   .cvs-report-manifest     the files of the last report, so that the next one removes its stale ones
// <case> and <channel> are the names reduced to [A-Za-z0-9._-] (others become '_'), made unique.
// A comparison the case plots against another channel is named "<channel> against <abscissa>" in
// the tables and headings, and its page says where each abscissa comes from and that the rating is
// over time all the same. A case's simulated curves without measurements get their own section
// ("Simulated curves (no measurements)"), each plot or, when its channel is missing, its error, and
// index.html counts them per case.
//
// Plain HTML 5 with a small inline style sheet: no script, no network resource, UTF-8, every text
// from the data HTML-escaped (invalid UTF-8 and control characters replaced by U+FFFD). Every link
// and image source is relative and resolves to a file of the report.
//
// Atomicity: the whole report is built in a hidden sibling folder of report_directory, which then
// takes report_directory's place in one step (pipeline/files/atomic_file:
// replace_directory_atomically), so a reader, or a run killed at any moment, finds the old report
// or the new one, whole, never a mix. Files of the previous report that this one no longer has
// (listed in the manifest, under cases/ or plots/) are left behind; everything else already in
// report_directory is carried over (hard links) unchanged.
#pragma once

#include "pipeline/comparison/case_validation.hpp"
#include "pipeline/diagnosis/diagnosis_summary.hpp"
#include "pipeline/validation/history_point.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cvs {

// Writes the report of `cases` into `report_directory` (created if missing). `history` maps
// history_key(case, channel) to that channel's earlier ratings in chronological order; a channel
// with at least two points gets a trend plot. A plot that gnuplot cannot draw is replaced on its
// page by the error, and index.html counts such plots. Throws std::runtime_error or
// std::filesystem::filesystem_error when the report cannot be written; the previous report then
// stays as it was, except for the files already renamed into place.
//
// `diagnoses` are the pages of `cvs diagnose` to link (find_diagnosis_summaries of e.g.
// <out>/diagnosis beside <out>/report; empty: none). With any, index.html gets a "Diagnoses"
// section: per page its case, verdict, rating before -> after, noise floor, the effects of its fix
// and its reason (an unreadable diagnosis.json is listed with its error), linked by a path
// relative to report_directory (std::filesystem::relative, percent-encoded). The pages themselves
// are neither copied nor touched.
void write_html_report(const std::vector<CaseValidation>& cases, const std::filesystem::path& report_directory,
                       const std::map<std::string, std::vector<HistoryPoint>>& history = {},
                       const std::vector<DiagnosisSummary>& diagnoses = {});

} // namespace cvs
