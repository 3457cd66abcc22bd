#include "pipeline/metrics/energy_balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace cvs {
namespace {

// Tolerance on a time shared by both curves, as a fraction of the mean step.
constexpr double time_tolerance = 1e-3;

void require_same_samples(const Signal& force, const Signal& deflection) {
  if (force.time.size() != force.values.size() || deflection.time.size() != deflection.values.size())
    throw std::invalid_argument("impact_energy: a curve's time and values differ in size");
  if (force.time.empty() || deflection.time.empty()) throw std::invalid_argument("impact_energy: a curve is empty");
  if (force.time.size() != deflection.time.size())
    throw std::invalid_argument("impact_energy: force and deflection differ in length (put them on a common base first)");
  const std::size_t n = force.time.size();
  const double mean_step = n > 1 ? (force.time.back() - force.time.front()) / static_cast<double>(n - 1) : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(force.values[i]) || !std::isfinite(deflection.values[i]))
      throw std::invalid_argument("impact_energy: a value is not finite");
    if (std::abs(force.time[i] - deflection.time[i]) > time_tolerance * mean_step)
      throw std::invalid_argument("impact_energy: force and deflection have different times (put them on a common base first)");
  }
}

// Trapezoid ∫ F dd over samples first..last.
double work(const std::vector<double>& force, const std::vector<double>& deflection, std::size_t first, std::size_t last) {
  double sum = 0.0;
  for (std::size_t i = first; i < last; ++i) sum += 0.5 * (force[i] + force[i + 1]) * (deflection[i + 1] - deflection[i]);
  return sum;
}

} // namespace

ImpactEnergy impact_energy(const Signal& force, const Signal& deflection) {
  require_same_samples(force, deflection);
  const std::vector<double>& d = deflection.values;
  const auto turn = static_cast<std::size_t>(std::max_element(d.begin(), d.end()) - d.begin());

  // Loading up to the maximum deflection, unloading after it.
  ImpactEnergy energy{};
  energy.absorbed = work(force.values, d, 0, turn);
  energy.returned = -work(force.values, d, turn, d.size() - 1);
  energy.maximum_deflection = d[turn];
  energy.time_of_maximum_deflection = deflection.time[turn];
  return energy;
}

} // namespace cvs
