// A 2D vector for the few places that want one; the hot loops work on SoA arrays.
#pragma once

namespace granpipe {

struct Vec2 {
    double x = 0.0;
    double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z component of the 2D cross product a x b.
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
/// The paper's rotation matrix ((0,-1),(1,0)) applied to n: the contact tangent.
inline Vec2 perp(Vec2 n) { return {-n.y, n.x}; }

}  // namespace granpipe
