#include "reports/kinematics_view.hpp"

#include "core/kinematic_frames.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace cvs::validation_report {

namespace {

// Drawing units: mm.
constexpr double scale = 1000.0;
constexpr int most_snapshots = 8;

std::string drawing_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

// The ellipse an ellipsoid casts on the X-Z plane: centre, semi-axes, angle (deg) from +X to +Z.
struct Shadow {
  double x = 0.0, z = 0.0, major = 0.0, minor = 0.0, angle = 0.0;
};

Shadow shadow_of(const KinematicEllipsoid& e, const KinematicFrame& frame) {
  // Placed in reference axes (segment -1): the identity pose.
  static constexpr std::array<double, 3> origin{0.0, 0.0, 0.0};
  static constexpr std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
  const auto& p = e.segment < 0 ? origin : frame.positions[e.segment];
  const auto& r = e.segment < 0 ? identity : frame.attitudes[e.segment]; // rows: segment axes in reference axes
  const auto& o = e.orientation;              // rows: ellipsoid axes in segment axes
  // Q = R^T O^T: columns are the ellipsoid's axes in reference axes.
  double q[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 3; ++k) sum += r[3 * k + i] * o[3 * j + k];
      q[i][j] = sum;
    }
  // M = Q diag(a^2) Q^T; its X-Z block is the shadow's.
  auto m = [&](int i, int j) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += q[i][k] * q[j][k] * e.semi_axes[k] * e.semi_axes[k];
    return sum;
  };
  const double xx = m(0, 0), xz = m(0, 2), zz = m(2, 2);
  const double mean = 0.5 * (xx + zz), spread = std::hypot(0.5 * (xx - zz), xz);
  Shadow shadow;
  for (int k = 0; k < 3; ++k) {
    shadow.x += r[3 * k + 0] * e.center[k];
    shadow.z += r[3 * k + 2] * e.center[k];
  }
  shadow.x += p[0];
  shadow.z += p[2];
  shadow.major = std::sqrt(std::max(0.0, mean + spread));
  shadow.minor = std::sqrt(std::max(0.0, mean - spread));
  shadow.angle = 0.5 * std::atan2(2.0 * xz, xx - zz) * 180.0 / M_PI;
  return shadow;
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), z0 = x0, x1 = -x0, z1 = -x0;
  void add(double x, double z, double margin) {
    x0 = std::min(x0, x - margin), x1 = std::max(x1, x + margin);
    z0 = std::min(z0, z - margin), z1 = std::max(z1, z + margin);
  }
};

// One frame's shapes (no <svg> around them).
std::string frame_shapes(const Kinematics& kinematics, const KinematicFrame& frame) {
  std::string svg;
  for (const auto& corners : kinematics.plane_corners) {
    const double x[4] = {corners[0], corners[3], corners[6] + corners[3] - corners[0], corners[6]};
    const double z[4] = {corners[2], corners[5], corners[8] + corners[5] - corners[2], corners[8]};
    svg += "<polygon class=\"plane\" points=\"";
    for (int k = 0; k < 4; ++k) svg += drawing_number(scale * x[k]) + "," + drawing_number(scale * z[k]) + " ";
    svg += "\"/>";
  }
  auto ellipse = [&](const KinematicEllipsoid& e, const char* kind) {
    const Shadow s = shadow_of(e, frame);
    if (!(s.major > 0.0)) return;
    svg += std::string("<ellipse class=\"") + kind + "\" cx=\"" + drawing_number(scale * s.x) + "\" cy=\"" + drawing_number(scale * s.z) +
           "\" rx=\"" + drawing_number(scale * s.major) + "\" ry=\"" + drawing_number(scale * s.minor) + "\" transform=\"rotate(" +
           drawing_number(s.angle) + " " + drawing_number(scale * s.x) + " " + drawing_number(scale * s.z) + ")\"/>";
  };
  // The bags first, behind the bodies; then the panels and the bodies.
  for (const KinematicEllipsoid& e : frame.airbags) ellipse(e, "bag");
  for (const KinematicEllipsoid& e : kinematics.ellipsoids) ellipse(e, e.segment < 0 ? "panel" : "body");
  for (const auto& belt : frame.belts) {
    svg += "<polyline class=\"belt\" points=\"";
    for (const auto& v : belt) svg += drawing_number(scale * v[0]) + "," + drawing_number(scale * v[2]) + " ";
    svg += "\"/>";
  }
  return svg;
}

std::string svg_open(const Box& box, const std::string& extra) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"side-view\"" + extra + " viewBox=\"" + drawing_number(scale * box.x0) +
         " " + drawing_number(scale * box.z0) + " " + drawing_number(scale * (box.x1 - box.x0)) + " " + drawing_number(scale * (box.z1 - box.z0)) +
         "\">";
}

std::string frame_milliseconds(double time) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f ms", 1000.0 * time);
  return text;
}

} // namespace

std::string kinematics_section(const Kinematics& kinematics) {
  if (kinematics.frames.empty() || kinematics.ellipsoids.empty()) return "";
  // The view: every body's shadow over the whole run, with a margin.
  Box box;
  for (const KinematicFrame& frame : kinematics.frames) {
    for (const KinematicEllipsoid& e : kinematics.ellipsoids) {
      const Shadow s = shadow_of(e, frame);
      box.add(s.x, s.z, s.major + 0.02);
    }
    for (const KinematicEllipsoid& e : frame.airbags) {
      const Shadow s = shadow_of(e, frame);
      if (s.major > 0.0) box.add(s.x, s.z, s.major + 0.02);
    }
  }
  const std::string style =
      "<style>.side-view{width:100%;max-width:420px;background:#fff;border:1px solid #ccc}"
      ".side-view .body{fill:#9ab;fill-opacity:.45;stroke:#345;stroke-width:1.5}"
      ".side-view .plane{fill:#ccc;fill-opacity:.5;stroke:#666;stroke-width:2}"
      ".side-view .panel{fill:#888;fill-opacity:.6;stroke:#444;stroke-width:1.5}"
      ".side-view .bag{fill:#fd8;fill-opacity:.35;stroke:#c90;stroke-width:1.5}"
      ".side-view .belt{fill:none;stroke:#c30;stroke-width:4}"
      ".snapshots{display:flex;flex-wrap:wrap;gap:8px}.snapshots figure{margin:0;width:200px}"
      ".snapshots figcaption{text-align:center}</style>\n";
  std::string html = "<h2>Kinematics (side view, X forward, Z down)</h2>\n" + style;
  // Snapshots at a round spacing, at most eight.
  const double end = kinematics.frames.back().time;
  const double step = kinematics.frames.size() > 1 ? kinematics.frames[1].time - kinematics.frames[0].time : end;
  // Fewer than most_snapshots intervals over the run, never finer than the frames.
  const double spacing = round_up_to_1_2_5(std::max(end / most_snapshots * (1.0 + 1e-9), step * (1.0 - 1e-9)));
  html += "<div class=\"snapshots\">\n";
  double next = 0.0;
  for (const KinematicFrame& frame : kinematics.frames) {
    if (frame.time + 1e-9 < next) continue;
    html += "<figure>" + svg_open(box, "") + frame_shapes(kinematics, frame) + "</svg><figcaption>" +
            frame_milliseconds(frame.time) + "</figcaption></figure>\n";
    next += spacing;
  }
  html += "</div>\n";
  // The animation: every frame a group, one shown at a time.
  html += "<h3>Animation</h3>\n<div class=\"animation\">" + svg_open(box, " id=\"kinematics-animation\"");
  for (std::size_t f = 0; f < kinematics.frames.size(); ++f)
    html += std::string("<g class=\"frame\"") + (f == 0 ? "" : " style=\"display:none\"") + " data-time=\"" +
            frame_milliseconds(kinematics.frames[f].time) + "\">" + frame_shapes(kinematics, kinematics.frames[f]) + "</g>";
  html += "</svg><br><button type=\"button\" id=\"kinematics-play\">play</button> "
          "<input type=\"range\" id=\"kinematics-slider\" min=\"0\" max=\"" +
          std::to_string(kinematics.frames.size() - 1) +
          "\" value=\"0\"> <span id=\"kinematics-time\">0 ms</span></div>\n"
          "<script>(function(){var frames=document.querySelectorAll('#kinematics-animation .frame');"
          "var slider=document.getElementById('kinematics-slider'),label=document.getElementById('kinematics-time');"
          "var shown=0,timer=null;function show(i){frames[shown].style.display='none';shown=i;"
          "frames[i].style.display='';slider.value=i;label.textContent=frames[i].getAttribute('data-time');}"
          "slider.addEventListener('input',function(){show(+slider.value);});"
          "document.getElementById('kinematics-play').addEventListener('click',function(){"
          "if(timer){clearInterval(timer);timer=null;return;}"
          "timer=setInterval(function(){show((shown+1)%frames.length);},80);});})();</script>\n";
  return html;
}

} // namespace cvs::validation_report
