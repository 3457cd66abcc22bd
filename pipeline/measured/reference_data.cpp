#include "pipeline/measured/reference_data.hpp"

#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/measured/reference_solutions.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

namespace cvs {

namespace {

constexpr double degree = std::numbers::pi / 180.0;
constexpr double interval = 1e-4;

void write_curve(const std::filesystem::path& folder, const std::string& channel, const std::string& unit,
                 const std::vector<double>& time, const std::vector<double>& values, const std::string& provenance) {
  std::filesystem::create_directories(folder);
  MeasuredDataset dataset;
  dataset.test_name = folder.filename().string() + " exact solution";
  MeasuredChannel curve;
  curve.name = channel;
  curve.unit = unit;
  curve.sampling_interval = interval;
  curve.first_time = 0.0;
  curve.time = time;
  curve.values = values;
  curve.filter_class = "none";
  curve.source = "exact solution, see PROVENANCE.md";
  dataset.channels.push_back(curve);
  write_measured_csv(dataset, folder / "exact.csv");
  std::ofstream(folder / "PROVENANCE.md") << provenance;
}

// Section 3.3's two-joint neck: x = (theta_1 head, theta_2 neck) from the vertical.
void two_joint_neck(const std::filesystem::path& directory) {
  const double g = 386.088, k = 29.95 / degree, v = 0.171 / degree;
  const double m1 = 9.67 / g, m2 = 1.82 / g, i1 = 0.2562, i2 = 0.01179, r1 = 1.438, r2 = 4.37;
  Eigen::Matrix2d mass, stiffness;
  mass << i1 + m1 * r1 * r1, m1 * r1 * r2, m1 * r1 * r2, i2 + 0.25 * m2 * r2 * r2 + m1 * r2 * r2;
  stiffness << k, -k, -k, 2 * k;
  const auto response = linear_free_response(mass, stiffness * (v / k), stiffness, Eigen::Vector2d(2.0 * degree, 0.0), 1.0, interval);
  std::vector<double> time, head;
  for (std::size_t i = 0; i < response.size(); ++i) {
    time.push_back(i * interval);
    head.push_back(response[i][0] / degree);
  }
  write_curve(directory / "neck_two_joint_oscillation", "head.pitch", "deg", time, head,
              "# Exact reference: two-joint neck\n\nThe linearised two-degree-of-freedom system of the report's equation (3.1), Section 3.3:\n"
              "I11 = I1 + m1 r1^2, I12 = m1 r1 r2, I22 = I2 + m2 r2^2 / 4 + m1 r2^2, stiffness [k -k; -k 2k] with\n"
              "k = 29.95 in-lb/deg, damping v/k times it with v = 0.171 in-lb-s/deg; head 9.67 lb, I1 = 0.2562,\n"
              "neck 1.82 lb, I2 = 0.01179 lb-in-s^2, r1 = 1.438 in, r2 = 4.37 in. Released with the head at 2 deg,\n"
              "the neck at 0. x(t) = exp(A t) x0, evaluated by one matrix exponential step of 0.1 ms applied\n"
              "repeatedly (exact for the linear system). Made by `cvs reference`.\n");
}

// Section 3.5's torsion fixtures: x = (neck, fixture) twist.
void torsion_fixtures(const std::filesystem::path& directory) {
  const double k = 1593.0, v = 5.5, neck = 0.005;
  const double fixtures[] = {0.183, 0.810, 1.437};
  for (int n = 0; n < 3; ++n) {
    Eigen::Matrix2d mass, stiffness;
    mass << neck, 0, 0, fixtures[n];
    stiffness << 2 * k, -k, -k, k;
    const auto response = linear_free_response(mass, stiffness * (v / k), stiffness, Eigen::Vector2d(0.0, 0.0349066), 1.0, interval);
    std::vector<double> time, twist;
    for (std::size_t i = 0; i < response.size(); ++i) {
      time.push_back(i * interval);
      twist.push_back(response[i][1] / degree);
    }
    const std::string name = "neck_torsion_fixture_" + std::to_string(n + 1);
    write_curve(directory / name, "fixture.yaw", "deg", time, twist,
                "# Exact reference: neck torsion, fixture " + std::to_string(n + 1) +
                    "\n\nThe two-joint torsion model of the report's Section 3.5: neck torsional inertia 0.005, fixture " +
                    std::to_string(fixtures[n]) +
                    " lb-in-s^2, k = 1593 lb-in/rad and v = 5.5 lb-in-s/rad at each joint;\nthe fixture released twisted "
                    "0.0349066 rad. x(t) = exp(A t) x0 (exact for the linear system). Made by `cvs reference`.\n");
  }
}

void compound_pendulum(const std::filesystem::path& directory) {
  const double g = 386.088, mass = 180.37 / g, inertia = 389.55, arm = 62.60;
  const double omega = std::sqrt(mass * arm * g / (inertia + mass * arm * arm));
  const Signal swing = compound_pendulum_swing(-54.0 * degree, omega, 1.0, interval);
  std::vector<double> pitch;
  for (double value : swing.values) pitch.push_back(value / degree);
  write_curve(directory / "compound_pendulum", "pendulum.pitch", "deg", swing.time, pitch,
              "# Exact reference: compound pendulum\n\nW = 180.37 lb, I = 389.55 lb-in-s^2 about the CG, CG 62.60 in below "
              "a frictionless pin, released at rest at -54 deg (report Section 4.2.2):\ntheta(t) = 2 asin(k sn(K - Omega t, k)), "
              "k = sin 27 deg, Omega^2 = m g r / (I + m r^2). Made by `cvs reference`.\n");
}

} // namespace

void write_reference_curves(const std::filesystem::path& directory) {
  compound_pendulum(directory);
  two_joint_neck(directory);
  torsion_fixtures(directory);
}

} // namespace cvs
