#include <algorithm>
#include <cmath>

#include "duo/core/scenario.hpp"

namespace duo::core {
namespace {

// The smallest circle enclosing two circles.
Circle enclose(const Circle& a, const Circle& b) {
  Circle out;
  const Vec2 ab = b.center - a.center;
  const double d = ab.norm();
  if (d + b.radius <= a.radius) {
    out.center = a.center;
    out.radius = a.radius;
  } else if (d + a.radius <= b.radius) {
    out.center = b.center;
    out.radius = b.radius;
  } else {
    out.radius = 0.5 * (d + a.radius + b.radius);
    // From a's far side to b's far side along the line of centres.
    out.center = a.center + ab / d * (out.radius - a.radius);
  }
  out.objects = a.objects;
  out.objects.insert(out.objects.end(), b.objects.begin(), b.objects.end());
  std::sort(out.objects.begin(), out.objects.end());
  return out;
}

}  // namespace

std::vector<Circle> merge_object_circles(const std::vector<ObjectSpec>& objects, double margin) {
  std::vector<Circle> circles;
  circles.reserve(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    circles.push_back(
        {objects[i].position, objects[i].size / std::sqrt(2.0) + margin, {static_cast<int>(i)}});
  }
  // Merge the most deeply overlapping pair first, until no two overlap. Deepest first gives the
  // same circles whatever order the objects are listed in (barring exactly equal overlaps).
  while (circles.size() > 1) {
    double deepest = 0;
    std::size_t best_i = 0, best_j = 0;
    for (std::size_t i = 0; i < circles.size(); ++i) {
      for (std::size_t j = i + 1; j < circles.size(); ++j) {
        const double overlap =
            circles[i].radius + circles[j].radius - (circles[i].center - circles[j].center).norm();
        if (overlap > deepest) {
          deepest = overlap;
          best_i = i;
          best_j = j;
        }
      }
    }
    if (deepest <= 0) break;  // circles that only touch are not merged
    Circle merged = enclose(circles[best_i], circles[best_j]);
    circles.erase(circles.begin() + static_cast<std::ptrdiff_t>(best_j));
    circles[best_i] = std::move(merged);
  }
  // Report them in the order of their first object.
  std::sort(circles.begin(), circles.end(),
            [](const Circle& a, const Circle& b) { return a.objects.front() < b.objects.front(); });
  return circles;
}

}  // namespace duo::core
