// GLSL sources. The light diminishing follows Doom's R_InitLightTables: a sector's light level
// picks a starting COLORMAP, walls and sprites darken with their scale (2560 / depth, at most
// 47 steps), floors and ceilings with their distance in steps of 16 units (at most 127).
#include "render/shaders.h"

namespace gamecomic::render::shaders {

const char* const kSceneVertex = R"glsl(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aTexel;
layout(location = 2) in vec3 aNormal;
layout(location = 3) in uvec4 aRect;    // atlas x, y, width, height
layout(location = 4) in uvec4 aInfo;    // light level, material, flags, translation
layout(location = 5) in uint aEntity;   // entity index + 1, 0 for the world
uniform mat4 uViewProjection;
out vec3 vWorld;
out vec2 vTexel;
out vec3 vNormal;
flat out uvec4 vRect;
flat out uvec4 vInfo;
flat out uint vEntity;
void main() {
  vWorld = aPosition;
  vTexel = aTexel;
  vNormal = aNormal;
  vRect = aRect;
  vInfo = aInfo;
  vEntity = aEntity;
  gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)glsl";

const char* const kSceneFragment = R"glsl(
in vec3 vWorld;
in vec2 vTexel;
in vec3 vNormal;
flat in uvec4 vRect;
flat in uvec4 vInfo;
flat in uint vEntity;
uniform usampler2D uWorldAtlas;   // r: palette index, g: 255 where opaque
uniform usampler2D uSpriteAtlas;
uniform int uSpriteMagnify;  // sprite pictures are in the atlas this many times their size
uniform sampler2D uColormap;      // 256 x 34: the palette colour of COLORMAP[level][index]
uniform usampler2D uTranslations;  // 16 x colours: the palette index of each green ramp entry
uniform vec3 uEye;
uniform vec3 uForward;
layout(location = 0) out vec4 oColor;
layout(location = 1) out float oDepth;
layout(location = 2) out uint oId;
layout(location = 3) out uint oMaterial;
layout(location = 4) out vec4 oNormal;

const uint kFlagSky = 1u;
const uint kFlagSprite = 2u;
const uint kFlagFullBright = 4u;
const uint kFlagClampV = 8u;
const uint kMaterialWall = 1u;
const uint kMaterialFloor = 2u;
const uint kMaterialCeiling = 3u;

int colormapLevel(uint light, uint material, float depth) {
  int lightnum = int(light) >> 4;
  int startmap = (15 - lightnum) * 4;
  float d = max(depth, 1.0);
  int level;
  if (material == kMaterialFloor || material == kMaterialCeiling) {
    int j = min(int(d / 16.0), 127);
    level = startmap - (160 / (j + 1)) / 2;
  } else {
    int j = min(int(2560.0 / d), 47);
    level = startmap - j / 2;
  }
  return clamp(level, 0, 31);
}

void main() {
  vec3 toFragment = vWorld - uEye;
  float depth = dot(toFragment, uForward);
  uint flags = vInfo.z;
  ivec2 size = ivec2(vRect.zw);
  ivec2 texel;
  if ((flags & kFlagSky) != 0u) {
    // Doom's sky: 1024 columns around the viewer, row 100 at the horizon, one row per unit of
    // 160 * tan(elevation), the top row repeated above.
    float column = floor(atan(toFragment.y, toFragment.x) * (512.0 / 3.14159265358979));
    float row = floor(100.0 - 160.0 * toFragment.z / max(length(toFragment.xy), 1e-4));
    texel = ivec2(int(mod(column, float(size.x))), clamp(int(row), 0, size.y - 1));
  } else if ((flags & kFlagSprite) != 0u) {
    texel = clamp(ivec2(floor(vTexel * float(uSpriteMagnify))), ivec2(0),
                  size * uSpriteMagnify - 1);
  } else {
    texel = ivec2(mod(floor(vTexel), vec2(size)));
    if ((flags & kFlagClampV) != 0u) texel.y = clamp(int(floor(vTexel.y)), 0, size.y - 1);
  }
  texel += ivec2(vRect.xy);
  uvec2 picture = (flags & kFlagSprite) != 0u ? texelFetch(uSpriteAtlas, texel, 0).rg
                                              : texelFetch(uWorldAtlas, texel, 0).rg;
#if ALPHA_TEST
  if (picture.g == 0u) discard;
#endif
  uint index = picture.r;
  if (vInfo.w != 0u && index >= 112u && index < 128u) {
    // A player's colour: the green ramp translated, row vInfo.w of the translations.
    index = texelFetch(uTranslations, ivec2(int(index) - 112, int(vInfo.w)), 0).r;
  }
  int level = (flags & (kFlagSky | kFlagFullBright)) != 0u ? 0
                                                           : colormapLevel(vInfo.x, vInfo.y, depth);
  oColor = vec4(texelFetch(uColormap, ivec2(int(index), level), 0).rgb, 1.0);
  oDepth = depth;
  oId = vEntity;
  oMaterial = vInfo.y;
  vec3 n = normalize(vNormal);
  if (dot(n, toFragment) > 0.0) n = -n;  // the side facing the camera
  oNormal = vec4(n * 0.5 + 0.5, 1.0);  // alpha 1 tells a drawn pixel from the cleared 0
}
)glsl";

const char* const kFullScreenVertex = R"glsl(#version 330 core
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)glsl";

// Colour is the mean of the samples; the other buffers take sample 0, so that each pixel's
// depth, id, material and normal belong to one surface.
const char* const kResolveFragment = R"glsl(#version 330 core
uniform sampler2DMS uColor;
uniform sampler2DMS uDepth;
uniform usampler2DMS uIds;
uniform usampler2DMS uMaterial;
uniform sampler2DMS uNormal;
uniform int uSamples;
layout(location = 0) out vec4 oColor;
layout(location = 1) out float oDepth;
layout(location = 2) out uint oId;
layout(location = 3) out uint oMaterial;
layout(location = 4) out vec4 oNormal;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < uSamples; ++i) sum += texelFetch(uColor, p, i);
  oColor = sum / float(uSamples);
  oDepth = texelFetch(uDepth, p, 0).r;
  oId = texelFetch(uIds, p, 0).r;
  oMaterial = texelFetch(uMaterial, p, 0).r;
  oNormal = texelFetch(uNormal, p, 0);
}
)glsl";

}  // namespace gamecomic::render::shaders
