#pragma once
// A point or displacement of the scene (metres-like units, +y up).
#include <cmath>

namespace tooluse::sim {

struct Vec2 {
  double x = 0;
  double y = 0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
inline double squared_norm(Vec2 a) { return a.x * a.x + a.y * a.y; }
inline double distance(Vec2 a, Vec2 b) { return std::sqrt(squared_norm(a - b)); }

// Closed interval [min, max] (a sensory bound, a view).
struct Interval {
  double min = 0;
  double max = 0;
  double clip(double v) const { return v < min ? min : (v > max ? max : v); }
  double width() const { return max - min; }
};

}  // namespace tooluse::sim
