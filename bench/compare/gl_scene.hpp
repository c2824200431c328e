// A BenchScene set up in one GL implementation: an OSMesa context on the program's
// buffer, the fixed-function state, the geometry compiled into display lists and, for
// per-pixel scenes on an implementation with GLSL (Mesa), a shader program that
// evaluates the same fixed-function lighting per pixel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gl_api.hpp"
#include "scenes.hpp"

namespace compare {

// How per-pixel lighting is asked for.
enum class PixelLighting {
  kPhongWin,  // glShadeModel(GL_PHONG_WIN): softlight's extension
  kGlsl,      // a GLSL 1.10 program built from the scene's lights (GL 2.0)
};

class GlScene {
 public:
  // Creates the context and makes it current on the calling thread (current contexts
  // are per library, so one context of each library can be current at once). Throws
  // std::runtime_error on a GL error or a shader that does not compile.
  GlScene(const GlApi& api, const BenchScene& scene, PixelLighting pixel_lighting);
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;

  // One timed frame: clear, draw everything (one glCallList), glFinish, and read the
  // 8-bit RGBA image back with glReadPixels.
  void frame();
  // Throws std::runtime_error when GL has raised an error since the last check.
  void check(const char* step) const;

  // The last read-back image: RGBA8, rows bottom to top (GL's window order).
  const std::vector<std::uint8_t>& pixels() const { return readback_; }
  std::string renderer() const;  // GL_RENDERER, GL_VERSION

 private:
  const GlApi& gl_;
  int width_, height_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> color_;     // the OSMesa colour buffer
  std::vector<std::uint8_t> readback_;  // glReadPixels destination
  GLuint first_list_ = 0;
  GLsizei list_count_ = 0;
  GLuint scene_list_ = 0;
  GLuint program_ = 0;
};

// The fragment shader of the GLSL path for `scene`: the GL 1.x lighting equation of
// the scene's lights (Blinn-Phong, infinite viewer, front material, single colour,
// clamped), with each light's type fixed at generation time as a fixed-function
// implementation specializes its code on the enabled state.
std::string fragment_shader_source(const BenchScene& scene);
std::string vertex_shader_source();

}  // namespace compare
