// A small scene built in code for the renderer's tests: a 512 x 256 room, 128 high, with
// flat-coloured pictures generated here (no game data), a patch of sky in the ceiling and a
// sprite whose eight rotations each have a colour of their own.
#pragma once

#include "render/gl_context.h"
#include "render/scene.h"

namespace gamecomic::render::testing {

// The palette has 8 hues of 32 shades: index hue * 32 + shade, shade 0 the brightest; the
// colormap darkens by shades, so light level changes are visible and exact.
inline constexpr int kShades = 32;
inline int paletteIndex(int hue, int shade) { return hue * kShades + shade; }

// Hues of the room's pictures.
inline constexpr int kFloorHue = 1;
inline constexpr int kCeilingHue = 2;
inline constexpr int kWallHue = 3;
inline constexpr int kFarWallHue = 4;
inline constexpr int kSkyHue = 5;
// Rotation r (0..7) of the test sprite "TEST" frame A has hue kSpriteHue0 + (r % 2), and its
// shade is r, so a test can tell the rotation by the colour drawn.
inline constexpr int kSpriteHue0 = 6;

inline constexpr float kRoomLength = 512;  // along x
inline constexpr float kRoomWidth = 256;   // along y
inline constexpr float kRoomHeight = 128;
inline constexpr int kRoomLight = 192;

// The room's scene; lightLevel is the light of every surface.
RenderScene roomScene(int lightLevel = kRoomLight);
// One GL context for the whole test program.
GlContext& testContext();
// The RGB of a palette index (as the renderer draws it unlit).
void paletteColor(const RenderScene& scene, int index, uint8_t rgb[3]);

}  // namespace gamecomic::render::testing
