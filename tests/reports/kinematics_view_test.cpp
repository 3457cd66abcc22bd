#include "reports/kinematics_view.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cvs::validation_report {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A sphere of 50 mm falling 10 mm per frame, 141 frames 1 ms apart, beside a belt.
Kinematics falling_sphere() {
  Kinematics kinematics;
  kinematics.segments = {"ball"};
  kinematics.ellipsoids = {{0, {0.05, 0.05, 0.05}, {0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  kinematics.belts = {"strap"};
  for (int f = 0; f <= 140; ++f) {
    KinematicFrame frame;
    frame.time = 0.001 * f;
    frame.positions = {{0.0, 0.0, 0.01 * f}};
    frame.attitudes = {{1, 0, 0, 0, 1, 0, 0, 0, 1}};
    frame.belts = {{{-0.1, 0.0, 0.0}, {0.0, 0.0, 0.01 * f}}};
    kinematics.frames.push_back(frame);
  }
  return kinematics;
}

TEST(KinematicsView, NothingWithoutFrames) { EXPECT_EQ(kinematics_section(Kinematics{}), ""); }

TEST(KinematicsView, SnapshotsAtRoundTimesAndEveryFrameAnimated) {
  const std::string html = kinematics_section(falling_sphere());
  // 0.14 s: snapshots every 20 ms (eight), then the animation's 141 frames.
  EXPECT_EQ(count(html, "<figure>"), 8u);
  EXPECT_NE(html.find("<figcaption>140 ms</figcaption>"), std::string::npos);
  EXPECT_EQ(count(html, "<g class=\"frame\""), 141u);
  EXPECT_EQ(count(html, "<ellipse"), 8u + 141u);
  EXPECT_EQ(count(html, "<polyline class=\"belt\""), 8u + 141u);
  // The sphere's shadow is a 50 mm circle; at 20 ms it is 200 mm down (Z down, as the SVG's y).
  EXPECT_NE(html.find("cx=\"0.0\" cy=\"200.0\" rx=\"50.0\" ry=\"50.0\""), std::string::npos);
  EXPECT_NE(html.find("<script>"), std::string::npos);
  EXPECT_EQ(count(html, "id=\"kinematics-animation\""), 1u);
  EXPECT_EQ(html.find("http"), html.find("http://www.w3.org/2000/svg")) << "nothing fetched: only the SVG namespace";
}

TEST(KinematicsView, AirBagIsDrawnAtItsSizeInEachFrameBehindTheBodiesAndItsPanelsFixed) {
  Kinematics kinematics = falling_sphere();
  // A panel fixed in the vehicle and a spherical bag growing from 0 to 200 mm over the run.
  kinematics.ellipsoids.push_back({-1, {0.01, 0.3, 0.1}, {0.5, 0.0, 0.0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}});
  kinematics.airbags = {"bag"};
  for (std::size_t f = 0; f < kinematics.frames.size(); ++f) {
    const double radius = 0.2 * f / 140.0;
    kinematics.frames[f].airbags = {{-1, {radius, radius, radius}, {0.3, 0.0, 0.0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  }
  const std::string html = kinematics_section(kinematics);
  // Frame 0's bag has no size and is left out.
  EXPECT_EQ(count(html, "<ellipse class=\"bag\""), 7u + 140u);
  EXPECT_EQ(count(html, "<ellipse class=\"panel\""), 8u + 141u);
  EXPECT_NE(html.find("<ellipse class=\"bag\" cx=\"300.0\" cy=\"0.0\" rx=\"200.0\" ry=\"200.0\""), std::string::npos) << "at 140 ms";
  EXPECT_NE(html.find("<ellipse class=\"panel\" cx=\"500.0\" cy=\"0.0\" rx=\"100.0\" ry=\"10.0\""), std::string::npos);
  EXPECT_LT(html.find("class=\"bag\""), html.find("class=\"body\"", html.find("class=\"bag\""))) << "bag drawn before the bodies";
}

} // namespace
} // namespace cvs::validation_report
