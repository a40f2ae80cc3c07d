// The GL backend inside someone else's GL state: the viewer calls it from an ImGui draw
// callback, where ImGui's OpenGL3 backend has its shader program, vertex array and vertex buffer
// bound. The backend must still draw correctly and hand the state back unchanged.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <vector>

#include "clogbox/render/gl_backend.h"
#include "offscreen/offscreen_context.h"

namespace clogbox::render {
namespace {

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  return s;
}

std::vector<uint8_t> read(int w, int h) {
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  return px;
}

TEST(GlState, DrawsCorrectlyUnderAShaderCallersStateAndRestoresIt) {
  auto ctx = offscreen::create_offscreen_context(64, 64);
  // A caller's state: program, vertex array, vertex buffer full of junk, odd viewport, no blend.
  const GLuint program = glCreateProgram();
  glAttachShader(program,
                 compile(GL_VERTEX_SHADER,
                         "#version 130\nin vec2 p; void main() { gl_Position = vec4(p, 0, 1); }"));
  glAttachShader(program,
                 compile(GL_FRAGMENT_SHADER,
                         "#version 130\nout vec4 c; void main() { c = vec4(1, 0, 1, 1); }"));
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  ASSERT_TRUE(linked);
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  std::vector<float> junk(4096, 123.0f);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(junk.size() * sizeof(float)), junk.data(),
               GL_STATIC_DRAW);
  glUseProgram(program);
  glViewport(3, 4, 10, 10);
  glDisable(GL_BLEND);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  DrawList list;
  list.fill_rect({16, 16}, {48, 48}, {1, 0, 0, 1});
  GlRenderer renderer;
  GlTarget target;
  target.framebuffer_width = 64;
  target.framebuffer_height = 64;
  renderer.draw(list, target);
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  GLint got_program = 0, got_vao = 0, got_vbo = 0, viewport[4] = {};
  glGetIntegerv(GL_CURRENT_PROGRAM, &got_program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &got_vao);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &got_vbo);
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(got_program, static_cast<GLint>(program));
  EXPECT_EQ(got_vao, static_cast<GLint>(vao));
  EXPECT_EQ(got_vbo, static_cast<GLint>(vbo));
  EXPECT_EQ(viewport[0], 3);
  EXPECT_EQ(viewport[2], 10);
  EXPECT_FALSE(glIsEnabled(GL_BLEND));

  // The picture: a red square on white (cleared), nothing magenta from the caller's program.
  glUseProgram(0);
  const std::vector<uint8_t> px = read(64, 64);
  auto at = [&](int x, int y_from_top) {
    return px.data() + (static_cast<size_t>(63 - y_from_top) * 64 + x) * 4;
  };
  EXPECT_EQ(at(32, 32)[0], 255);
  EXPECT_EQ(at(32, 32)[1], 0);
  EXPECT_EQ(at(32, 32)[2], 0);
  EXPECT_EQ(at(2, 2)[0], 255);
  EXPECT_EQ(at(2, 2)[1], 255);
  EXPECT_EQ(at(2, 2)[2], 255);
  renderer.release();
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(program);
}

}  // namespace
}  // namespace clogbox::render
