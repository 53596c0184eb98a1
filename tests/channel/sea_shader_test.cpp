// The sea the channel draws is the server's sea: the real vertex shader
// (glsl::kSeaVert, the source the renderer links) is compiled on OSMesa and
// run over known rest points with transform feedback; its displaced
// positions and normals are compared with shared/sea's Gerstner sum
// (sea::Sea::Displace, double precision) — not with a C++ copy of the GLSL.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "channel/gl_context.h"
#include "channel/sea_terms.h"
#include "channel/shaders.h"
#include "sea/gerstner.h"

namespace cox::channel {
namespace {

sea::Sea TestSea() {
  sea::SeaParams p;
  p.swell.push_back({1.5, 9.0, 250.0, 0.6, 0.3});
  sea::SeaStateDef d;
  d.wmo_code = 4;
  d.components = 16;
  d.seed = 11;
  p.sea_state = d;
  return sea::Sea(p);
}

/// One rest point's output of the sea vertex shader.
struct ShaderOut {
  Eigen::Vector3f pos;     ///< v_pos: camera-relative, here origin-relative (u_eye_z = 0)
  Eigen::Vector3f normal;  ///< v_normal, not normalised
};

/// Compiles `vert_src` as the sea vertex shader, captures v_pos and v_normal
/// by transform feedback for each rest point (x, y relative to the origin,
/// grid spacing) with the waves packed as the renderer packs them.
/// Throws GlError on a compile or link failure.
std::vector<ShaderOut> RunSeaShader(const std::string& vert_src, const PackedWaves& w,
                                    const std::vector<Eigen::Vector3f>& rest) {
  const GLuint vs = glCreateShader(GL_VERTEX_SHADER);
  const char* src = vert_src.c_str();
  glShaderSource(vs, 1, &src, nullptr);
  glCompileShader(vs);
  GLint ok = 0;
  glGetShaderiv(vs, GL_COMPILE_STATUS, &ok);
  char log[4096] = {0};
  if (!ok) {
    glGetShaderInfoLog(vs, sizeof log, nullptr, log);
    throw GlError(std::string("sea vertex shader: ") + log);
  }
  const GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  const char* varyings[] = {"v_pos", "v_normal"};
  glTransformFeedbackVaryings(prog, 2, varyings, GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(prog);
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    glGetProgramInfoLog(prog, sizeof log, nullptr, log);
    throw GlError(std::string("sea program: ") + log);
  }
  glDeleteShader(vs);
  glUseProgram(prog);
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_proj"), 1, GL_FALSE, identity);
  glUniform1f(glGetUniformLocation(prog, "u_eye_z"), 0.0f);
  glUniform1i(glGetUniformLocation(prog, "u_waves"), static_cast<GLint>(w.a.size()));
  if (!w.a.empty()) {
    glUniform4fv(glGetUniformLocation(prog, "u_wave_a"), static_cast<GLsizei>(w.a.size()), w.a[0].data());
    glUniform4fv(glGetUniformLocation(prog, "u_wave_b"), static_cast<GLsizei>(w.b.size()), w.b[0].data());
  }

  GLuint vao = 0, vbo = 0, tfo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(rest.size() * sizeof(Eigen::Vector3f)), rest.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
  const GLsizeiptr out_bytes = static_cast<GLsizeiptr>(rest.size() * 6 * sizeof(float));
  glGenBuffers(1, &tfo);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, tfo);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, out_bytes, nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, tfo);

  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(rest.size()));
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glFinish();

  std::vector<float> raw(rest.size() * 6);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out_bytes, raw.data());
  const GLenum err = glGetError();
  glDeleteBuffers(1, &tfo);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(prog);
  if (err != GL_NO_ERROR) throw GlError("GL error " + std::to_string(err) + " running the sea shader");
  std::vector<ShaderOut> out(rest.size());
  for (size_t i = 0; i < rest.size(); ++i) {
    out[i].pos = Eigen::Vector3f(raw[6 * i], raw[6 * i + 1], raw[6 * i + 2]);
    out[i].normal = Eigen::Vector3f(raw[6 * i + 3], raw[6 * i + 4], raw[6 * i + 5]);
  }
  return out;
}

/// The server's surface normal at rest point (x0, y0): the cross product of
/// the displaced surface's tangents along x0 and y0 (central differences).
Eigen::Vector3d ServerNormal(const sea::Sea& s, double x0, double y0, double t) {
  const double h = 1e-3;
  const Eigen::Vector3d tx = (s.Displace(x0 + h, y0, t) - s.Displace(x0 - h, y0, t)) / (2 * h);
  const Eigen::Vector3d ty = (s.Displace(x0, y0 + h, t) - s.Displace(x0, y0 - h, t)) / (2 * h);
  return tx.cross(ty).normalized();
}

/// Largest distance [m] between the shader's and the server's displaced
/// points, and largest angle [rad] between their normals, over a grid of rest
/// points around a far origin an hour into the run.
struct Gap {
  double pos_m{0}, normal_rad{0};
};

Gap CompareWithServer(const std::string& vert_src) {
  const sea::Sea s = TestSea();
  const Eigen::Vector2d origin(1234.5, -3456.25);
  const double t = 3600.0 + 0.37;
  const PackedWaves w = PackWaves(s, t, origin);
  EXPECT_EQ(w.a.size(), s.components().size());
  std::vector<Eigen::Vector3f> rest;
  for (float dx : {-30.0f, -2.5f, 0.0f, 4.0f, 55.0f}) {
    for (float dy : {-40.0f, 0.0f, 7.5f, 25.0f}) rest.emplace_back(dx, dy, 0.0f);  // spacing 0: no fade
  }
  const std::vector<ShaderOut> out = RunSeaShader(vert_src, w, rest);
  Gap g;
  for (size_t i = 0; i < rest.size(); ++i) {
    const double x0 = origin.x() + rest[i].x(), y0 = origin.y() + rest[i].y();
    const Eigen::Vector3d exact = s.Displace(x0, y0, t);
    const Eigen::Vector3d got(out[i].pos.x() + origin.x(), out[i].pos.y() + origin.y(), out[i].pos.z());
    g.pos_m = std::max(g.pos_m, (got - exact).norm());
    const Eigen::Vector3d n = out[i].normal.cast<double>().normalized();
    g.normal_rad = std::max(g.normal_rad, std::acos(std::min(1.0, n.dot(ServerNormal(s, x0, y0, t)))));
  }
  return g;
}

class SeaShader : public ::testing::Test {
 protected:
  GlContext gl_;  // current on this thread
};

// Far from the world origin and an hour into the run the float shader lands
// within 2 mm of the double-precision surface and its normal within 0.1°.
TEST_F(SeaShader, TheDrawnSeaIsTheServersSea) {
  const Gap g = CompareWithServer(glsl::kSeaVert);
  EXPECT_LT(g.pos_m, 2e-3);
  EXPECT_LT(g.normal_rad, 0.1 * 3.14159265 / 180.0);
}

/// kSeaVert with `from` replaced by `to` (which must occur exactly once).
std::string Mutant(const std::string& from, const std::string& to) {
  std::string src = glsl::kSeaVert;
  const size_t at = src.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(src.find(from, at + 1), std::string::npos) << from;
  if (at != std::string::npos) src.replace(at, from.size(), to);
  return src;
}

// The comparison can fail: shaders one slip away from the real one are told
// apart by centimetres or degrees, not by a rounding error.
TEST_F(SeaShader, ShadersWithOneSlipAreCaught) {
  // The horizontal displacement's sign flipped (crests pinched the wrong way).
  EXPECT_GT(CompareWithServer(Mutant("p += f * vec3(-b.x * s, -b.y * s, a.w * c);",
                                     "p += f * vec3(b.x * s, b.y * s, a.w * c);")).pos_m, 0.05);
  // The phase read with the wrong sign.
  EXPECT_GT(CompareWithServer(Mutant("float th = a.x * x0.x + a.y * x0.y + a.z;",
                                     "float th = a.x * x0.x + a.y * x0.y - a.z;")).pos_m, 0.05);
  // Heave from sin instead of cos (a quarter-wave phase error).
  EXPECT_GT(CompareWithServer(Mutant("a.w * c);", "a.w * s);")).pos_m, 0.05);
  // A tangent's slope sign flipped: the positions hold, the normal leans.
  EXPECT_GT(CompareWithServer(Mutant("-a.w * a.x * s);", "a.w * a.x * s);")).normal_rad, 1.0 * 3.14159265 / 180.0);
}

// A grid too coarse for a wave fades it out in the shader (LOD, 4 spacings
// per wavelength full, 2 none): on a 5 m grid the 10 m wave is gone.
TEST_F(SeaShader, CoarseGridsFadeShortWaves) {
  sea::SeaParams p;
  p.swell.push_back({1.0, 2.53, 0.0, 0.5, 0.7});  // ~10 m wavelength in deep water (T = 2.53 s)
  const sea::Sea s(p);
  const PackedWaves w = PackWaves(s, 1.0, {0, 0});
  ASSERT_EQ(w.a.size(), 1u);
  const float lambda = 6.2831853f / w.b[0].z();
  ASSERT_NEAR(lambda, 10.0f, 0.1f);
  const Eigen::Vector3d exact = s.Displace(1.0, 2.0, 1.0);
  ASSERT_GT(std::abs(exact.z()), 0.1);  // a point off the zero crossing: a fade shows
  const Eigen::Vector3d rest(1.0, 2.0, 0.0);
  const std::vector<ShaderOut> out =
      RunSeaShader(glsl::kSeaVert, w, {{1.0f, 2.0f, 0.0f}, {1.0f, 2.0f, lambda / 4}, {1.0f, 2.0f, 3 * lambda / 8},
                                        {1.0f, 2.0f, lambda / 2}});
  const auto gap = [&](int i, double weight) { return (out[i].pos.cast<double>() - (rest + weight * (exact - rest))).norm(); };
  EXPECT_LT(gap(0, 1.0), 1e-4);  // spacing 0: no fade
  EXPECT_LT(gap(1, 1.0), 1e-4);  // 4 spacings a wavelength: full
  EXPECT_LT(gap(2, 0.5), 1e-4);  // 8/3 spacings: half
  EXPECT_LT(gap(3, 0.0), 1e-4);  // 2 spacings: the rest point
}

TEST_F(SeaShader, CalmSeaIsTheRestGrid) {
  const PackedWaves w = PackWaves(sea::Sea(), 10.0, {0, 0});
  EXPECT_TRUE(w.a.empty());
  const std::vector<ShaderOut> out = RunSeaShader(glsl::kSeaVert, w, {{3.0f, 4.0f, 1.0f}});
  EXPECT_EQ(out[0].pos, Eigen::Vector3f(3, 4, 0));
  EXPECT_EQ(out[0].normal, Eigen::Vector3f(0, 0, 1));
}

}  // namespace
}  // namespace cox::channel
