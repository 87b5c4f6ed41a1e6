#include "render/camera.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace deco {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180; }


Box3 usableBox(const Box3& box) {
  if (!isFinite(box.min) || !isFinite(box.max) || !(box.min.x <= box.max.x && box.min.y <= box.max.y &&
                                                     box.min.z <= box.max.z))
    return {{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}};
  return box;
}

void checkAngles(const ViewAngles& a) {
  if (!std::isfinite(a.azimuth) || !std::isfinite(a.elevation))
    throw std::invalid_argument("the view's azimuth and elevation must be finite numbers of degrees");
  if (a.elevation < -90 || a.elevation > 90)
    throw std::invalid_argument("the view's elevation must be in [-90, 90] degrees");
  if (a.distance && !(*a.distance > 0 && std::isfinite(*a.distance)))
    throw std::invalid_argument("the view's distance must be a positive, finite number of scene units");
}

}  // namespace

Camera::Camera(const Box3& scene, const ViewAngles& angles, const OutputOptions& options, const PointVisitor& fit) {
  checkAngles(angles);
  Box3 box = usableBox(scene);
  Vector3 center = (box.min + box.max) / 2;
  double radius = ((box.max - box.min) / 2).length();
  if (!(radius > 0) || !std::isfinite(radius)) radius = 0.5;
  double az = radians(angles.azimuth), el = radians(angles.elevation);
  Vector3 toEye{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  right_ = {std::cos(az), 0, -std::sin(az)};
  forward_ = toEye * -1;
  up_ = right_.cross(forward_);
  double halfField = radians(kFieldOfView / 2);
  double distance = angles.distance.value_or(radius / std::sin(halfField));
  eye_ = center + toEye * distance;
  far_ = (distance + radius) * 1.01;
  near_ = std::max((distance - radius) * 0.99, far_ * 1e-4);

  // The window on the image plane at unit distance (x right, y up).
  Bounds2 window;
  if (angles.distance) {
    double t = std::tan(halfField);
    window.add({-t, -t});
    window.add({t, t});
  } else {
    auto see = [&](Vector3 p) {
      Vector3 c = p - eye_;
      double depth = c.dot(forward_);
      if (depth > 0) window.add({c.dot(right_) / depth, c.dot(up_) / depth});
    };
    if (fit) fit(see);
    if (window.empty())
      for (int i = 0; i < 8; ++i)
        see({i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z});
  }
  OutputOptions fitted = options;
  fitted.yUp = true;
  view_ = View(window, fitted);
}

Projected Camera::project(Vector3 scene) const {
  Vector3 c = scene - eye_;
  double depth = c.dot(forward_);
  return {view_.toPixel({c.dot(right_) / depth, c.dot(up_) / depth, 0}), depth};
}

std::array<float, 16> Camera::clipMatrix() const {
  const Frame& out = view_.toOutput();
  double s = view_.scale(), w = view_.width(), h = view_.height();
  double tx = out.position.x, ty = out.position.y;
  // Rows of the projection (camera coordinates → clip) and of the eye's frame (scene → camera).
  double projection[4][4] = {{2 * s / w, 0, 2 * tx / w - 1, 0},
                             {0, 2 * s / h, 1 - 2 * ty / h, 0},
                             {0, 0, (far_ + near_) / (far_ - near_), -2 * far_ * near_ / (far_ - near_)},
                             {0, 0, 1, 0}};
  double eyeFrame[4][4] = {{right_.x, right_.y, right_.z, -right_.dot(eye_)},
                           {up_.x, up_.y, up_.z, -up_.dot(eye_)},
                           {forward_.x, forward_.y, forward_.z, -forward_.dot(eye_)},
                           {0, 0, 0, 1}};
  std::array<float, 16> m{};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += projection[row][k] * eyeFrame[k][col];
      m[col * 4 + row] = static_cast<float>(sum);
    }
  return m;
}

ViewAngles parseViewAngles(const std::string& text, const std::string& option) {
  ViewAngles angles;
  if (text == "plan") {
    angles.plan = true;
    return angles;
  }
  std::vector<double> numbers;
  size_t start = 0;
  while (true) {
    size_t comma = text.find(',', start);
    std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double value = 0;
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size())
      throw std::invalid_argument(option + " " + text + ": expected AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees, "
                                  "scene units) or plan");
    numbers.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (numbers.size() < 2 || numbers.size() > 3)
    throw std::invalid_argument(option + " " + text + ": expected AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees, "
                                "scene units) or plan");
  angles.azimuth = numbers[0];
  angles.elevation = numbers[1];
  if (numbers.size() == 3) angles.distance = numbers[2];
  try {
    checkAngles(angles);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + " " + text + ": " + e.what());
  }
  return angles;
}

}  // namespace deco
