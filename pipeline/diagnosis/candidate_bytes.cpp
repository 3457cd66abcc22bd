#include "pipeline/diagnosis/candidate_bytes.hpp"

#include "pipeline/ranks/bytes.hpp"

#include <stdexcept>

namespace cvs {

namespace {

// The same field order both ways: `Bytes` a ByteWriter (put) or a ByteReader (take).
void put_field(ByteWriter& bytes, const auto& value) { bytes.put(value); }
void put_field(ByteReader& bytes, auto& value) { bytes.take(value); }

template <class Bytes, class Item, class Each>
void list_field(Bytes& bytes, Item& items, const Each& each) {
  if constexpr (std::is_same_v<Bytes, ByteWriter>) {
    bytes.put(static_cast<std::uint64_t>(items.size()));
  } else {
    items.resize(bytes.count());
  }
  for (auto& item : items) each(bytes, item);
}

template <class Bytes, class SignalType>
void signal_field(Bytes& bytes, SignalType& signal) {
  put_field(bytes, signal.time);
  put_field(bytes, signal.values);
}

template <class Bytes, class Candidate>
void candidate_fields(Bytes& bytes, Candidate& c) {
  put_field(bytes, c.effect);
  put_field(bytes, c.on);
  put_field(bytes, c.correction);
  put_field(bytes, c.information_criterion);
  put_field(bytes, c.correlated);
  list_field(bytes, c.parameters, [](Bytes& b, auto& p) {
    put_field(b, p.name);
    put_field(b, p.unit);
    put_field(b, p.value);
    put_field(b, p.uncertainty);
    put_field(b, p.fitted);
    put_field(b, p.at_bound);
  });
  put_field(bytes, c.rating_before);
  put_field(bytes, c.rating_after);
  put_field(bytes, c.objective_before);
  put_field(bytes, c.objective_after);
  put_field(bytes, c.f_statistic);
  put_field(bytes, c.claimed);
  list_field(bytes, c.channels, [](Bytes& b, auto& change) {
    put_field(b, change.channel);
    put_field(b, change.rating_before);
    put_field(b, change.rating_after);
  });
  put_field(bytes, c.evidence);
  list_field(bytes, c.simulated, [](Bytes& b, auto& signal) { signal_field(b, signal); });
  list_field(bytes, c.residuals, [](Bytes& b, auto& residual) {
    signal_field(b, residual.curve);
    put_field(b, residual.spectrum.frequency);
    put_field(b, residual.spectrum.amplitude);
    put_field(b, residual.spectrum_error);
  });
  put_field(bytes, c.evaluations);
  put_field(bytes, c.screened);
  put_field(bytes, c.optimistic_objective);
  put_field(bytes, c.error);
}

} // namespace

std::string candidate_to_bytes(const CandidateDiagnosis& candidate) {
  ByteWriter bytes;
  candidate_fields(bytes, candidate);
  return bytes.bytes();
}

CandidateDiagnosis candidate_from_bytes(const std::string& bytes) {
  ByteReader reader(bytes);
  CandidateDiagnosis candidate;
  candidate_fields(reader, candidate);
  if (!reader.at_end()) throw std::runtime_error("bytes from another rank run on past a candidate");
  return candidate;
}

} // namespace cvs
