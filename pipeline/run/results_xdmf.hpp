// An XDMF 3 description of a run, so that ParaView (its XDMF3 readers) opens it: a temporal
// collection with one grid per kinematic frame, whose points are the segments' centres of gravity
// (Polyvertex, reference axes, m; CVS's Z down) carrying each segment's attitude as a 9-component
// tensor (rows = segment axes in reference axes) and its index, and whose field data are every
// channel's value at the frame's output sample. Self-contained: every number is written into the
// XDMF as the shortest text that reads back to the same double (XDMF readers disagree on the index
// order of two-dimensional HDF5 hyperslabs: libxdmf reads a row of /kinematics/segment_positions
// column-major). A run without kinematic frames (a quasi-static one) gives one point at the origin
// per output sample (at most 100, evenly spaced) carrying the channels. Written beside the results
// file, same name with the extension .xdmf.
#pragma once

#include "core/results.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

// The output samples the XDMF's grids stand at: each kinematic frame's (the sample nearest its
// time), or without frames every k-th sample, at most `most` of them.
std::vector<std::size_t> xdmf_sample_indices(const Results& results, std::size_t most = 100);

// The XDMF text of `results`.
std::string results_xdmf(const Results& results);

// `results_file` with the extension .xdmf.
std::filesystem::path xdmf_path_of(const std::filesystem::path& results_file);

// Writes results_xdmf beside `results_file`, atomically.
void write_results_xdmf(const Results& results, const std::filesystem::path& results_file);

} // namespace cvs
