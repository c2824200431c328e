// Render options shared by every front end, the engine object that renders scenes, and
// render(): the C++ API's entry point.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

#include "softlight/antialiasing.hpp"
#include "softlight/image.hpp"
#include "softlight/math.hpp"
#include "softlight/raster.hpp"
#include "softlight/shading.hpp"
#include "softlight/ssao.hpp"

namespace softlight {

struct RenderOptions {
  int width = 640;   // image width in pixels, 1..kMaxImageSide
  int height = 480;  // image height in pixels, 1..kMaxImageSide
  ShadingMode shading = ShadingMode::kPhong;
  Reflection reflection = Reflection::kBlinnPhong;
  Viewer viewer = Viewer::kLocal;
  FlatPoint flat_point = FlatPoint::kCentroid;
  // Back faces (clockwise in the image) are lit with the flipped normal and the
  // object's back material.
  bool two_sided = false;
  // Specular added after the ambient + diffuse colour is clamped (and textured), as
  // GL_SEPARATE_SPECULAR_COLOR; otherwise all terms are summed and clamped together.
  bool separate_specular = false;
  CullMode cull = CullMode::kNone;
  // Renormalize normals after transformation (glEnable(GL_NORMALIZE)). With false,
  // normals are used as the normal matrix leaves them.
  bool normalize_normals = true;
  // Worker threads; 0 means one per core. The image does not depend on this.
  int threads = 0;
  // Side of the screen tiles threads work on, in pixels: 0 for the default (64), or 8,
  // 16, 32 or 64. The image does not depend on this either.
  int tile_size = 0;
  // Memory the renderer may hold at once for transformed vertices and set-up triangles,
  // in bytes; 0 for the default (96 MiB). Bigger scenes are drawn in batches of
  // consecutive triangles within it. The image does not depend on this either.
  std::size_t batch_bytes = 0;
  Vec4 background{0, 0, 0, 1};  // linear RGBA
  Gamma gamma = Gamma::kLinear;
  PixelFormat format = PixelFormat::kRgba8;  // kRgba32f keeps full precision (values in [0, 1])
  RenderOutput output = RenderOutput::kColor;
  // Samples per pixel: 1, 4, 8 or 16. Each sample is a render with the projection moved
  // by its sub-pixel offset, resolved in linear light before `gamma` is applied. Applies
  // to kColor and the term outputs; kNormal, kDepth and kAmbientOcclusion are buffers
  // and take one sample at the pixel centre.
  int samples = 1;
  SamplePattern sample_pattern = SamplePattern::kRotatedGrid;
  ResolveFilter filter = ResolveFilter::kBox;
  SsaoOptions ssao;
  // Clip the diffuse term at zero, max(N.L, 0), as the equation requires. false shows
  // the "negative light" error: a light behind the surface subtracts (for teaching).
  bool clip_negative = true;
  // Scale each material's specular colour by the normalisation of its lobe, (a + 8) /
  // (8 pi) for Blinn-Phong and (a + 2) / (2 pi) for Phong (a = shininess), so a
  // highlight keeps its energy as the shininess changes: sharper and brighter, or wider
  // and dimmer. Off: the OpenGL equation as it is.
  bool energy_conserving = false;
  // Called from worker threads with the fraction of the image done (0..1], at most once
  // per tile; the callee synchronizes. May be empty.
  std::function<void(double)> progress;
};

struct Scene;

// The engine: worker threads, frame memory, depth and sample buffers and the SSAO
// buffers that renders reuse, so that rendering many images neither starts threads
// nor faults in fresh memory per image. A program that renders repeatedly keeps one
// (or one per thread that renders at the same time). The thread count is
// options.threads of each render; a change restarts the workers. One Renderer renders
// one image at a time: concurrent calls on the same Renderer are not allowed.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the scene to a new image of options.width x options.height in
  // options.format. Throws InputError for an invalid scene and LimitError for sizes
  // beyond the limits; the Renderer stays usable after either.
  Image render(const Scene& scene, const RenderOptions& options);

 private:
  struct Engine;
  std::unique_ptr<Engine> engine_;
};

// render() through a Renderer the library keeps for callers that hold none; a caller
// rendering while that one is busy (another thread) gets a fresh Renderer for the call.
Image render(const Scene& scene, const RenderOptions& options);

}  // namespace softlight
