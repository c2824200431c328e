// Screen-space ambient occlusion: a post-process on a frame's eye-space positions and
// normals that estimates, per pixel, how much of the hemisphere above the surface is
// blocked by nearby geometry. docs/ssao-and-antialiasing.md describes the method.
#pragma once

#include <cstdint>
#include <vector>

#include "softlight/math.hpp"
#include "softlight/ssao.hpp"

namespace softlight {

class ThreadPool;

// Throws InputError unless radius is finite and >= kMinSsaoRadius, samples is
// 1..kMaxSsaoSamples and strength is in 0..kMaxSsaoStrength.
void validate_ssao(const SsaoOptions& options);

// The buffers SSAO reads, all width * height, row 0 at the top of the picture.
struct SsaoBuffers {
  int width = 0, height = 0;
  std::vector<Vec3> positions;        // eye-space position of the visible surface
  std::vector<Vec3> normals;          // eye-space unit normal
  std::vector<std::uint8_t> covered;  // 1 where a surface is, 0 for the background
  Mat4 clip_from_eye;                 // projects samples back to pixels
};

// Fills `buffers` from window depth (in [0, 1], glDepthRange 0..1, the viewport the
// whole target) and encoded normals (RGBA floats n * 0.5 + 0.5 as RenderOutput::kNormal
// writes them, alpha 0 where nothing was drawn). Positions are unprojected at pixel
// centres in double precision. Normals clearly facing away (back faces drawn without
// two-sided lighting) are turned to face the viewer.
void ssao_buffers_from_normal_pass(const float* depth, const float* normal_rgba, int width, int height,
                                   const Mat4& clip_from_eye, SsaoBuffers& buffers);

// Writes width * height factors in [0, 1] to `factors` (1 unoccluded, and for the
// background). The result depends only on the buffers and options: not on `pool`'s
// size nor on the order rows are computed in. `pool` may be null (one thread).
// `scratch`, when given, holds the unblurred factors between calls.
void compute_ssao(const SsaoBuffers& buffers, const SsaoOptions& options, float* factors, ThreadPool* pool,
                  std::vector<float>* scratch = nullptr);

}  // namespace softlight
