// The GLSL programs of the renderer: the scene pass and the multisample resolve.
#pragma once

namespace gamecomic::render::shaders {

extern const char* const kSceneVertex;
// Without its first line: compiled twice, after "#version 330 core" and "#define ALPHA_TEST 0"
// (opaque surfaces, which keep early depth tests) or 1 (masked walls and sprites).
extern const char* const kSceneFragment;
extern const char* const kFullScreenVertex;
extern const char* const kResolveFragment;

// Vertex flags (SceneVertex info.z in the GPU layout).
inline constexpr unsigned kFlagSky = 1u;
inline constexpr unsigned kFlagSprite = 2u;
inline constexpr unsigned kFlagFullBright = 4u;
inline constexpr unsigned kFlagClampV = 8u;

}  // namespace gamecomic::render::shaders
