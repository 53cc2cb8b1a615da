#pragma once

#include <cstdint>

namespace fdit::viz {

struct Rgba {
  double r, g, b, a = 1.0;
  // 0xRRGGBB as the hex colour SVG and HTML use.
  std::uint32_t hex() const;
};

// (1 - t) a + t b, channel by channel: mix(c, white, 0.7) is c faded to a pale tint that stays
// opaque, so faded marks neither darken where they overlap nor need compositing.
Rgba mix(const Rgba& a, const Rgba& b, double t);

// The paper's colour language (Fig. 2, 3 captions), shared by the 2D slices, the 3D view and
// the inspector so that a colour means one thing everywhere.
namespace palette {
inline constexpr Rgba kFreeSpace{1.0, 1.0, 1.0};
inline constexpr Rgba kObstacle{0.62, 0.62, 0.62};        // gray walls
inline constexpr Rgba kValidSample{0.12, 0.35, 0.85};     // blue, positive charge
inline constexpr Rgba kInvalidSample{0.85, 0.10, 0.10};   // red, negative charge
inline constexpr Rgba kResultantForce{0.05, 0.60, 0.15};  // green
inline constexpr Rgba kSearchEllipse{1.0, 0.55, 0.0};     // orange
inline constexpr Rgba kPath{0.85, 0.0, 0.75};             // magenta
inline constexpr Rgba kTree{0.0, 0.0, 0.0};               // thin black
inline constexpr Rgba kInformedSet{0.45, 0.45, 0.45};
inline constexpr Rgba kStart{0.0, 0.55, 0.55};       // teal, as the paper's labels
inline constexpr Rgba kGoal{0.55, 0.0, 0.45};        // purple
inline constexpr Rgba kCollision{0.95, 0.05, 0.05};  // a colliding link in 3D
// A charge's force on the query vertex: darker than its sample, so arrow and dot stay apart.
inline constexpr Rgba kAttraction{0.05, 0.20, 0.55};
inline constexpr Rgba kRepulsion{0.55, 0.02, 0.02};
inline constexpr Rgba kQueryVertex{0.0, 0.0, 0.0};
inline constexpr Rgba kInk{0.15, 0.15, 0.15};  // frames, ticks and text of a figure
}  // namespace palette

}  // namespace fdit::viz
