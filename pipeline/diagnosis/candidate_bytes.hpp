// A candidate's fit as bytes, for the diagnosis's fits spread over MPI ranks
// (pipeline/ranks/rank_tasks): every field, doubles exactly, so that a fit made on another
// rank is the one made here, bit for bit.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"

#include <string>

namespace cvs {

std::string candidate_to_bytes(const CandidateDiagnosis& candidate);
// Throws std::runtime_error when the bytes end early or run on past a candidate.
CandidateDiagnosis candidate_from_bytes(const std::string& bytes);

} // namespace cvs
