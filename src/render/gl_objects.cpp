// The renderer's stateless OpenGL objects (see gl_objects.h).
#include "render/gl_objects.h"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace gamecomic::render {
namespace {

GLuint compileShader(GLenum type, std::initializer_list<const char*> sources) {
  const GLuint shader = glCreateShader(type);
  const std::vector<const char*> parts(sources);
  glShaderSource(shader, static_cast<GLsizei>(parts.size()), parts.data(), nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return shader;
}

}  // namespace

GLuint linkProgram(std::initializer_list<const char*> vertexSources,
                   std::initializer_list<const char*> fragmentSources) {
  const GLuint vertex = compileShader(GL_VERTEX_SHADER, vertexSources);
  const GLuint fragment = compileShader(GL_FRAGMENT_SHADER, fragmentSources);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("renderer: shaders do not link: ") + log);
  }
  return program;
}

std::array<glm::vec4, 6> frustumPlanes(const glm::mat4& m) {
  const glm::vec4 row0(m[0][0], m[1][0], m[2][0], m[3][0]);
  const glm::vec4 row1(m[0][1], m[1][1], m[2][1], m[3][1]);
  const glm::vec4 row2(m[0][2], m[1][2], m[2][2], m[3][2]);
  const glm::vec4 row3(m[0][3], m[1][3], m[2][3], m[3][3]);
  return {row3 + row0, row3 - row0, row3 + row1, row3 - row1, row3 + row2, row3 - row2};
}

bool boxInFrustum(const std::array<glm::vec4, 6>& planes, const glm::vec3& lo,
                  const glm::vec3& hi) {
  for (const glm::vec4& plane : planes) {
    const glm::vec3 far(plane.x >= 0 ? hi.x : lo.x, plane.y >= 0 ? hi.y : lo.y,
                        plane.z >= 0 ? hi.z : lo.z);
    if (plane.x * far.x + plane.y * far.y + plane.z * far.z + plane.w < 0) return false;
  }
  return true;
}

std::vector<uint8_t> pictureTexels(const IndexedPicture& picture) {
  std::vector<uint8_t> texels(static_cast<size_t>(picture.width) * picture.height * 2);
  for (size_t i = 0; i < texels.size() / 2; ++i) {
    texels[2 * i] = picture.index[i];
    texels[2 * i + 1] = picture.opaque[i] ? 255 : 0;
  }
  return texels;
}

void checkPicture(const IndexedPicture& picture, const char* what) {
  const size_t count = static_cast<size_t>(picture.width) * static_cast<size_t>(picture.height);
  if (picture.width <= 0 || picture.height <= 0 || picture.width > 65535 ||
      picture.height > 65535 || picture.index.size() != count || picture.opaque.size() != count) {
    throw std::invalid_argument(std::string("renderer: malformed ") + what + " picture");
  }
}

void setVertexLayout() {
  const auto stride = static_cast<GLsizei>(sizeof(GpuVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(GpuVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(GpuVertex, texel)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(GpuVertex, normal)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 4, GL_UNSIGNED_SHORT, stride,
                         reinterpret_cast<void*>(offsetof(GpuVertex, rect)));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 4, GL_UNSIGNED_BYTE, stride,
                         reinterpret_cast<void*>(offsetof(GpuVertex, info)));
  glEnableVertexAttribArray(5);
  glVertexAttribIPointer(5, 1, GL_UNSIGNED_INT, stride,
                         reinterpret_cast<void*>(offsetof(GpuVertex, entity)));
}

}  // namespace gamecomic::render
