// The diagnosis page of one case (`cvs diagnose`), for a safety engineer: the verdict
// (explained/unexplained) and its reason; the rating before -> after with every found effect and
// the noise floor; where the model fails, per channel (ISO/TS 18571 rating and components, grade,
// noise floor, an overlay of measured, baseline and the first search's best candidate with the
// inner corridor, the residual with the inner corridor and the windows outside it, the event
// timing, the residual's amplitude spectrum and its peaks), the impact energy balance; every
// candidate of every search ranked, with its fitted parameters (± uncertainty, at bound), rating,
// F statistic, claim and evidence (those that could not be fitted greyed, with their error); and
// the fix, the "effects" JSON fragment to paste into the case.
//
// Layout under directory (created if missing):
//   index.html                  the page (plain HTML 5, inline style sheet, no script, no network
//                               resource, UTF-8, every text from the data HTML-escaped; every link
//                               and image source relative, resolving to a file of the page)
//   diagnosis.json              to_json(diagnosis).dump(2) (invalid UTF-8 replaced)
//   plots/overlay-<channel>.svg, plots/residual-<channel>.svg, plots/spectrum-<channel>.svg
//                               gnuplot SVGs, curves decimated to at most 2000 points
//   .cvs-diagnosis-manifest     the files of the last page, so that the next one removes stale plots
// <channel> is the name reduced to [A-Za-z0-9._-] (others become '_'), made unique. A plot that
// gnuplot cannot draw is replaced on the page by the error.
//
// Written atomically as the validation report is: everything is built in a hidden staging
// directory inside `directory`, then renamed into place (plots, diagnosis.json, index.html), so the
// page only appears after the plots it shows. Nothing else in `directory` is touched. Throws
// std::runtime_error or std::filesystem::filesystem_error when the page cannot be written.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"

#include <filesystem>

namespace cvs {

void write_diagnosis_page(const Diagnosis& diagnosis, const std::filesystem::path& directory);

} // namespace cvs
