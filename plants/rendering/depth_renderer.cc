#include "tracepick/plants/rendering/depth_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tracepick::rendering {
namespace {

using Vec3 = Eigen::Vector3d;

// Vertices snap to 1/256 px (as GPUs do): exact integer edge functions make the top-left fill
// rule exact, so shared edges neither crack nor write twice.
constexpr int kSubBits = 8;
constexpr double kSubScale = 1 << kSubBits;
// Guard band (px beyond the image on each side): triangles reaching past it are clipped in 3D, so
// snapped coordinates stay below ~2^24 and every edge-function product fits in int64.
constexpr double kGuardPx = 32768.0;

struct ScreenVertex {
  std::int64_t x, y;  // fixed point, 1/256 px; pixel (i, j) has its centre at (256 i, 256 j)
  double w;           // 1 / z, interpolated linearly in screen space (perspective-correct)
};

// Floor / ceil of n / d for d > 0, exact in integers.
inline std::int64_t FloorDiv(std::int64_t n, std::int64_t d) {
  std::int64_t q = n / d;
  if ((n % d != 0) && (n < 0)) --q;
  return q;
}
inline std::int64_t CeilDiv(std::int64_t n, std::int64_t d) { return -FloorDiv(-n, d); }
// The same for the triangle setup's divisions by a variable: a double estimate (|n| < 2^53, so
// off by at most one) corrected exactly in integers, several times faster than idiv.
inline std::int64_t FloorDivFast(std::int64_t n, std::int64_t d) {
  std::int64_t q = static_cast<std::int64_t>(static_cast<double>(n) / static_cast<double>(d));
  while (q * d > n) --q;
  while ((q + 1) * d <= n) ++q;
  return q;
}
inline std::int64_t CeilDivFast(std::int64_t n, std::int64_t d) { return -FloorDivFast(-n, d); }

// Round half away from zero; an inline truncation (llround is a libm call). |x| < 2^30 here.
inline std::int64_t Round(double x) { return static_cast<std::int64_t>(x >= 0.0 ? x + 0.5 : x - 0.5); }

// Clip planes in C: inside when n . p + d >= 0. Plane 0 is the near plane, 1-4 the guard band.
struct ClipPlanes {
  Eigen::Vector4d plane[5];
  double Eval(int k, const Vec3& p) const { return plane[k].head<3>().dot(p) + plane[k][3]; }
  bool Inside(const Vec3& p) const {
    for (int k = 0; k < 5; ++k) {
      if (!(Eval(k, p) >= 0.0)) return false;
    }
    return true;
  }
};

// Everything one Render call shares between its row bands (read-only once built).
struct Frame {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  float init_w = 0.0f;  // z-buffer start value 1 / far: only nearer surfaces (larger 1/z) write
  ClipPlanes clip;
  std::vector<Vec3> p_C;              // every vertex in C
  std::vector<ScreenVertex> screen;   // its projection, valid where inside[i]
  std::vector<std::uint8_t> inside;   // inside all clip planes: the fast path needs no clipping

  ScreenVertex Project(const Vec3& p) const {
    const double inv_z = 1.0 / p.z();
    ScreenVertex s;
    s.x = Round((fx * p.x() * inv_z + cx) * kSubScale);
    s.y = Round((fy * p.y() * inv_z + cy) * kSubScale);
    s.w = inv_z;
    return s;
  }
};

struct Edge {
  std::int64_t a, b, c;  // E(X, Y) = a X + b Y + c at pixel centre (X, Y)
};

// Edge a -> b of a triangle with positive area (interior where E > 0).
inline Edge MakeEdge(const ScreenVertex& p, const ScreenVertex& q) {
  const std::int64_t dx = q.x - p.x, dy = q.y - p.y;
  return {-dy * static_cast<std::int64_t>(kSubScale), dx * static_cast<std::int64_t>(kSubScale),
          dy * p.x - dx * p.y};
}
// Top-left rule in v-down image coordinates: the interior gradient (-dy, dx) points right (a left
// edge) or straight down (a top edge). Centres exactly on other edges belong to the neighbour.
inline bool IsTopLeft(const ScreenVertex& p, const ScreenVertex& q) {
  const std::int64_t dx = q.x - p.x, dy = q.y - p.y;
  return dy < 0 || (dy == 0 && dx > 0);
}

// The z-buffer (1/z per pixel) and triangle-id buffer of the rows [row_begin, row_end).
struct Target {
  float* w;
  std::int32_t* ids;  // null when neither labels nor colour are wanted
  int width;
  int row_begin, row_end;
};

// The z-test of one span of n pixels: 1/z = base + slope i at pixel i; nearer (larger 1/z) wins.
// Branch-free: spans of a bin scene are short and their outcomes random, so a branchy loop
// mispredicts; SSE2 is part of x86-64, so this path needs no special build flags.
template <bool kIds>
inline void SpanDepthTest(float base, float slope, int n, std::int32_t id, float* w_row,
                          std::int32_t* id_row) {
  int i = 0;
#if defined(__SSE2__)
  const __m128 step = _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f);
  const __m128 slope4 = _mm_set1_ps(slope);
  const __m128i id4 = _mm_set1_epi32(id);
  for (; i + 4 <= n; i += 4) {
    const __m128 w = _mm_add_ps(_mm_set1_ps(base + slope * static_cast<float>(i)), _mm_mul_ps(slope4, step));
    const __m128 old = _mm_loadu_ps(w_row + i);
    const __m128 nearer = _mm_cmpgt_ps(w, old);
    _mm_storeu_ps(w_row + i, _mm_or_ps(_mm_and_ps(nearer, w), _mm_andnot_ps(nearer, old)));
    if constexpr (kIds) {
      const __m128i mask = _mm_castps_si128(nearer);
      __m128i* p = reinterpret_cast<__m128i*>(id_row + i);
      const __m128i old_id = _mm_loadu_si128(p);
      _mm_storeu_si128(p, _mm_or_si128(_mm_and_si128(mask, id4), _mm_andnot_si128(mask, old_id)));
    }
  }
#endif
  for (; i < n; ++i) {
    const float w = base + slope * static_cast<float>(i);
    if (w > w_row[i]) {
      w_row[i] = w;
      if constexpr (kIds) id_row[i] = id;
    }
  }
}

template <bool kIds>
void RasterizeTriangle(ScreenVertex v0, ScreenVertex v1, ScreenVertex v2, std::int32_t id,
                       const Target& t) {
  // Front faces (counter-clockwise seen from outside, i.e. from the camera) have negative area in
  // (u right, v down); culling here on the snapped vertices keeps closed meshes watertight.
  std::int64_t area = (v1.x - v0.x) * (v2.y - v0.y) - (v1.y - v0.y) * (v2.x - v0.x);
  if (area >= 0) return;  // back face or degenerate
  std::swap(v1, v2);
  area = -area;

  const std::int64_t sub = static_cast<std::int64_t>(kSubScale);
  const std::int64_t xmin = std::min({v0.x, v1.x, v2.x}), xmax = std::max({v0.x, v1.x, v2.x});
  const std::int64_t ymin = std::min({v0.y, v1.y, v2.y}), ymax = std::max({v0.y, v1.y, v2.y});
  const int x_begin = static_cast<int>(std::max<std::int64_t>(0, CeilDiv(xmin, sub)));
  const int x_last = static_cast<int>(std::min<std::int64_t>(t.width - 1, FloorDiv(xmax, sub)));
  const int y_begin = static_cast<int>(std::max<std::int64_t>(t.row_begin, CeilDiv(ymin, sub)));
  const int y_last = static_cast<int>(std::min<std::int64_t>(t.row_end - 1, FloorDiv(ymax, sub)));
  if (x_begin > x_last || y_begin > y_last) return;

  // e[k] is the edge opposite vertex k; its value / area is vertex k's barycentric weight.
  const Edge e[3] = {MakeEdge(v1, v2), MakeEdge(v2, v0), MakeEdge(v0, v1)};
  const std::int64_t bias[3] = {IsTopLeft(v1, v2) ? 0 : -1, IsTopLeft(v2, v0) ? 0 : -1,
                                IsTopLeft(v0, v1) ? 0 : -1};
  // 1/z = A X + B Y + C; the weights lie in [0, 1] inside, so a sliver cannot extrapolate depth.
  const double inv_area = 1.0 / static_cast<double>(area);
  const double A = (e[0].a * v0.w + e[1].a * v1.w + e[2].a * v2.w) * inv_area;
  const double B = (e[0].b * v0.w + e[1].b * v1.w + e[2].b * v2.w) * inv_area;
  const double C = (static_cast<double>(e[0].c) * v0.w + static_cast<double>(e[1].c) * v1.w +
                    static_cast<double>(e[2].c) * v2.w) *
                   inv_area;
  const float Af = static_cast<float>(A);

  // Each sloped edge bounds the span on one side; step that bound row by row exactly (a DDA
  // with quotient and remainder, no division per row: thin triangles of fine tessellations span
  // many rows of one or two pixels each). A horizontal edge bounds the rows instead.
  struct Bound {
    std::int64_t x;    // the bound on this row
    std::int64_t s;    // remainder, in [0, step)
    std::int64_t q;    // floor(b / step)
    std::int64_t rem;  // b - q step
    std::int64_t step; // |a|
  };
  Bound lower[3], upper[3];
  int n_lower = 0, n_upper = 0;
  std::int64_t row_first = y_begin, row_last = y_last;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t r = e[k].b * y_begin + e[k].c + bias[k];  // E + bias at (0, y_begin)
    if (e[k].a == 0) {
      // b y + c' >= 0 over the rows.
      if (e[k].b > 0) row_first = std::max(row_first, y_begin + CeilDivFast(-r, e[k].b));
      else if (e[k].b < 0) row_last = std::min(row_last, y_begin + FloorDivFast(r, -e[k].b));
      else if (r < 0) return;
      continue;
    }
    Bound bd;
    bd.step = e[k].a > 0 ? e[k].a : -e[k].a;
    bd.q = FloorDivFast(e[k].b, bd.step);
    bd.rem = e[k].b - bd.q * bd.step;
    if (e[k].a > 0) {  // a x + r >= 0  <=>  x >= ceil(-r / a); s = a x + r
      bd.x = CeilDivFast(-r, bd.step);
      bd.s = bd.step * bd.x + r;
      lower[n_lower++] = bd;
    } else {  // x <= floor(r / |a|); s = r - |a| x
      bd.x = FloorDivFast(r, bd.step);
      bd.s = r - bd.step * bd.x;
      upper[n_upper++] = bd;
    }
  }

  for (std::int64_t y = y_begin; y <= row_last; ++y) {
    std::int64_t lo = x_begin, hi = x_last;
    for (int k = 0; k < n_lower; ++k) lo = std::max(lo, lower[k].x);
    for (int k = 0; k < n_upper; ++k) hi = std::min(hi, upper[k].x);
    // Step to the next row: r += b.
    for (int k = 0; k < n_lower; ++k) {
      Bound& bd = lower[k];
      bd.s += bd.rem;
      const bool carry = bd.s >= bd.step;
      bd.s -= carry ? bd.step : 0;
      bd.x -= bd.q + carry;
    }
    for (int k = 0; k < n_upper; ++k) {
      Bound& bd = upper[k];
      bd.s += bd.rem;
      const bool carry = bd.s >= bd.step;
      bd.s -= carry ? bd.step : 0;
      bd.x += bd.q + carry;
    }
    if (lo > hi || y < row_first) continue;
    const int x0 = static_cast<int>(lo), n = static_cast<int>(hi - lo) + 1;
    // Evaluate the plane relative to the span start so float keeps its precision.
    const float base = static_cast<float>(A * x0 + B * y + C);
    float* w_row = t.w + static_cast<size_t>(y) * t.width + x0;
    std::int32_t* id_row = kIds ? t.ids + static_cast<size_t>(y) * t.width + x0 : nullptr;
    SpanDepthTest<kIds>(base, Af, n, id, w_row, id_row);
  }
}

// 1/z -> z in place where a surface was drawn (1/z > init_w = 1/far), 0 elsewhere.
void ResolveDepth(float init_w, size_t n, float* w) {
  size_t i = 0;
#if defined(__SSE2__)
  const __m128 init = _mm_set1_ps(init_w);
  const __m128 one = _mm_set1_ps(1.0f);
  for (; i + 4 <= n; i += 4) {
    const __m128 v = _mm_loadu_ps(w + i);
    const __m128 z = _mm_div_ps(one, _mm_max_ps(v, init));
    _mm_storeu_ps(w + i, _mm_and_ps(_mm_cmpgt_ps(v, init), z));
  }
#endif
  for (; i < n; ++i) w[i] = w[i] > init_w ? 1.0f / w[i] : 0.0f;
}

// Sutherland-Hodgman against one plane. The intersection is always computed from the inside
// vertex towards the outside one, so the two triangles sharing an edge get bit-identical points.
int ClipPolygon(const ClipPlanes& clip, int k, const Vec3* in, int n, Vec3* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = in[i];
    const Vec3& b = in[(i + 1) % n];
    const double da = clip.Eval(k, a), db = clip.Eval(k, b);
    const bool a_in = da >= 0.0, b_in = db >= 0.0;
    if (a_in) out[m++] = a;
    if (a_in != b_in) {
      const Vec3& p = a_in ? a : b;
      const Vec3& q = a_in ? b : a;
      const double dp = a_in ? da : db, dq = a_in ? db : da;
      out[m++] = p + (dp / (dp - dq)) * (q - p);
    }
  }
  return m;
}

template <bool kIds>
void RasterizeClipped(const Frame& f, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                      std::int32_t id, const Target& t) {
  Vec3 buffer_a[12], buffer_b[12];
  buffer_a[0] = p0;
  buffer_a[1] = p1;
  buffer_a[2] = p2;
  int n = 3;
  Vec3* in = buffer_a;
  Vec3* out = buffer_b;
  for (int k = 0; k < 5 && n >= 3; ++k) {
    n = ClipPolygon(f.clip, k, in, n, out);
    std::swap(in, out);
  }
  if (n < 3) return;
  ScreenVertex s[12];
  for (int i = 0; i < n; ++i) s[i] = f.Project(in[i]);
  for (int i = 1; i + 1 < n; ++i) RasterizeTriangle<kIds>(s[0], s[i], s[i + 1], id, t);
}

void CheckPose(const Eigen::Isometry3d& X, const std::string& name) {
  if (!X.matrix().allFinite()) {
    throw std::invalid_argument("DepthRenderer::Render: " + name + " is not finite");
  }
  const Eigen::Matrix3d R = X.linear();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > 1e-6 || R.determinant() < 0.0) {
    throw std::invalid_argument("DepthRenderer::Render: " + name +
                                " is not a rigid transform (rotation not orthonormal: |R^T R - I| = " +
                                std::to_string(error) + ", det " + std::to_string(R.determinant()) +
                                ")");
  }
}

void CheckOptions(const RenderOptions& o) {
  const auto fail = [](const std::string& field, double value, const std::string& rule) {
    throw std::invalid_argument("RenderOptions." + field + " = " + std::to_string(value) + ": " + rule);
  };
  if (!(o.near > 0.0) || !std::isfinite(o.near)) fail("near", o.near, "must be positive and finite");
  if (!(o.far > o.near) || !std::isfinite(o.far)) {
    fail("far", o.far, "must be finite and greater than near = " + std::to_string(o.near));
  }
  if (!(o.ambient >= 0.0 && o.ambient <= 1.0)) fail("ambient", o.ambient, "must lie in [0, 1]");
  if (o.threads < 1 || o.threads > 256) fail("threads", o.threads, "must lie in [1, 256]");
}

}  // namespace

DepthRenderer::DepthRenderer(RenderScene scene) : scene_(std::move(scene)) {
  vertex_offset_.assign(1, 0);
  triangle_offset_.assign(1, 0);
  for (int i = 0; i < scene_.size(); ++i) {
    const TriangleMesh& m = scene_.mesh(i).mesh;
    vertex_offset_.push_back(vertex_offset_.back() + static_cast<int>(m.vertices.size()));
    triangle_offset_.push_back(triangle_offset_.back() + static_cast<int>(m.triangles.size()));
    triangle_mesh_.insert(triangle_mesh_.end(), m.triangles.size(), i);
    triangle_label_.insert(triangle_label_.end(), m.triangles.size(), scene_.mesh(i).label);
  }
}

void DepthRenderer::Render(const std::vector<Eigen::Isometry3d>& X_WG, const Eigen::Isometry3d& X_WC,
                           const perception::CameraIntrinsics& K, const RenderOptions& options,
                           RenderOutput* out) const {
  if (out == nullptr) throw std::invalid_argument("DepthRenderer::Render: out is null");
  if (static_cast<int>(X_WG.size()) != scene_.size()) {
    throw std::invalid_argument("DepthRenderer::Render: got " + std::to_string(X_WG.size()) +
                                " poses X_WG for a scene of " + std::to_string(scene_.size()) +
                                " meshes (one pose per mesh, in RenderScene::Add order)");
  }
  CheckOptions(options);
  CheckPose(X_WC, "camera pose X_WC");
  for (size_t i = 0; i < X_WG.size(); ++i) CheckPose(X_WG[i], "X_WG[" + std::to_string(i) + "]");
  if (K.has_distortion()) {
    throw std::invalid_argument(
        "DepthRenderer::Render: intrinsics with lens distortion are not supported (a RealSense depth "
        "stream is rectified: use zero coefficients)");
  }

  Frame f;
  f.width = K.width();
  f.height = K.height();
  f.fx = K.fx();
  f.fy = K.fy();
  f.cx = K.cx();
  f.cy = K.cy();
  f.init_w = static_cast<float>(1.0 / options.far);
  const double g = kGuardPx;
  f.clip.plane[0] << 0, 0, 1, -options.near;                          // z >= near
  f.clip.plane[1] << f.fx, 0, f.cx + g, 0;                            // u >= -g
  f.clip.plane[2] << -f.fx, 0, (f.width - 1 + g) - f.cx, 0;           // u <= W - 1 + g
  f.clip.plane[3] << 0, f.fy, f.cy + g, 0;                            // v >= -g
  f.clip.plane[4] << 0, -f.fy, (f.height - 1 + g) - f.cy, 0;          // v <= H - 1 + g

  const int vertex_count = vertex_offset_.back();
  f.p_C.resize(vertex_count);
  f.screen.resize(vertex_count);
  f.inside.resize(vertex_count);
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  for (int m = 0; m < scene_.size(); ++m) {
    const Eigen::Isometry3d X_CG = X_CW * X_WG[m];
    const std::vector<Vec3>& vertices = scene_.mesh(m).mesh.vertices;
    const int offset = vertex_offset_[m];
    for (size_t j = 0; j < vertices.size(); ++j) {
      const Vec3 p = X_CG * vertices[j];
      f.p_C[offset + j] = p;
      f.inside[offset + j] = f.clip.Inside(p);
      if (f.inside[offset + j]) f.screen[offset + j] = f.Project(p);
    }
  }

  const int W = f.width, H = f.height;
  if (out->depth.width() != W || out->depth.height() != H) out->depth = perception::DepthImage(W, H);
  if (options.labels && (out->labels.width() != W || out->labels.height() != H)) {
    out->labels = perception::LabelImage(W, H);
  }
  if (options.color && (out->color.width() != W || out->color.height() != H)) {
    out->color = perception::ColorImage(W, H);
  }
  const bool want_ids = options.labels || options.color;
  // The label image doubles as the triangle-id buffer (both int32, row-major), so a render
  // allocates nothing image-sized when labels are wanted.
  std::vector<std::int32_t> id_scratch;
  std::int32_t* ids = nullptr;
  if (options.labels) {
    ids = out->labels.mutable_data().data();
  } else if (options.color) {
    id_scratch.resize(static_cast<size_t>(W) * H);
    ids = id_scratch.data();
  }
  float* w_buffer = out->depth.mutable_data().data();

  // Flat shading of triangle `id`: Lambert with the light at the camera, packed 0x01BBGGRR.
  const auto shade = [&](std::int32_t id) {
    const int m = triangle_mesh_[id];
    const Eigen::Vector3i& tri = scene_.mesh(m).mesh.triangles[id - triangle_offset_[m]];
    const int v_offset = vertex_offset_[m];
    const Vec3& a = f.p_C[v_offset + tri[0]];
    const Vec3& b = f.p_C[v_offset + tri[1]];
    const Vec3& c = f.p_C[v_offset + tri[2]];
    const Vec3 normal = (b - a).cross(c - a);
    const Vec3 centroid = (a + b + c) / 3.0;
    const double denom = normal.norm() * centroid.norm();
    const double cosine = denom > 0.0 ? std::abs(normal.dot(centroid)) / denom : 1.0;
    const double s = options.ambient + (1.0 - options.ambient) * std::min(1.0, cosine);
    const perception::Rgb base = scene_.mesh(m).color;
    const auto channel = [s](std::uint8_t v) {
      return static_cast<std::uint32_t>(std::lround(std::min(255.0, v * s)));
    };
    return 0x1000000u | channel(base.r) | (channel(base.g) << 8) | (channel(base.b) << 16);
  };

  const auto render_band = [&](int row_begin, int row_end) {
    std::fill(w_buffer + static_cast<size_t>(row_begin) * W, w_buffer + static_cast<size_t>(row_end) * W,
              f.init_w);
    const Target target{w_buffer, ids, W, row_begin, row_end};
    for (int m = 0; m < scene_.size(); ++m) {
      const std::vector<Eigen::Vector3i>& triangles = scene_.mesh(m).mesh.triangles;
      const int v_offset = vertex_offset_[m];
      const int t_offset = triangle_offset_[m];
      for (size_t j = 0; j < triangles.size(); ++j) {
        const int i0 = v_offset + triangles[j][0], i1 = v_offset + triangles[j][1],
                  i2 = v_offset + triangles[j][2];
        const std::int32_t id = t_offset + static_cast<std::int32_t>(j);
        if (f.inside[i0] && f.inside[i1] && f.inside[i2]) {
          if (want_ids) {
            RasterizeTriangle<true>(f.screen[i0], f.screen[i1], f.screen[i2], id, target);
          } else {
            RasterizeTriangle<false>(f.screen[i0], f.screen[i1], f.screen[i2], id, target);
          }
        } else if (want_ids) {
          RasterizeClipped<true>(f, f.p_C[i0], f.p_C[i1], f.p_C[i2], id, target);
        } else {
          RasterizeClipped<false>(f, f.p_C[i0], f.p_C[i1], f.p_C[i2], id, target);
        }
      }
    }

    // Resolve: 1/z -> z, then triangle id -> flat-shaded colour and label (the label overwrites
    // the id in place).
    const size_t begin = static_cast<size_t>(row_begin) * W, end = static_cast<size_t>(row_end) * W;
    const float init_w = f.init_w;
    ResolveDepth(init_w, end - begin, w_buffer + begin);
    if (options.color) {
      // One pass over the ids: colour (flat shading computed once per triangle seen) and, in the
      // same cache line, the label that then overwrites the id.
      struct Seen {
        std::uint32_t packed;  // 0 = not shaded yet
        std::int32_t label;
      };
      std::vector<Seen> seen(static_cast<size_t>(triangle_offset_.back()), Seen{0u, 0});
      Seen* cache = seen.data();
      std::uint8_t* rgb = out->color.mutable_data().data();
      const float* depth = w_buffer;
      std::int32_t* id_buffer = ids;
      const bool labels = options.labels;
      for (size_t i = begin; i < end; ++i) {
        std::uint32_t packed = 0u;
        std::int32_t label = perception::LabelImage::kNone;
        if (depth[i] > 0.0f) {
          const std::int32_t id = id_buffer[i];
          Seen& entry = cache[id];
          if (entry.packed == 0u) entry = Seen{shade(id), triangle_label_[id]};
          packed = entry.packed;
          label = entry.label;
        }
        std::uint8_t* px = rgb + 3 * i;
        px[0] = static_cast<std::uint8_t>(packed);
        px[1] = static_cast<std::uint8_t>(packed >> 8);
        px[2] = static_cast<std::uint8_t>(packed >> 16);
        if (labels) id_buffer[i] = label;
      }
    } else if (options.labels && triangle_label_.empty()) {
      std::fill(ids + begin, ids + end, perception::LabelImage::kNone);
    } else if (options.labels) {
      const std::int32_t* label = triangle_label_.data();
      for (size_t i = begin; i < end; ++i) {
        const bool hit = w_buffer[i] > 0.0f;
        const std::int32_t l = label[hit ? ids[i] : 0];  // ids of missed pixels are stale
        ids[i] = hit ? l : 0;
      }
    }
  };

  const int threads = std::min(options.threads, H);
  if (threads <= 1) {
    render_band(0, H);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(threads - 1);
  try {
    for (int k = 1; k < threads; ++k) {
      workers.emplace_back(render_band, H * k / threads, H * (k + 1) / threads);
    }
  } catch (...) {  // no thread to spare: join those started (a joinable thread must not die)
    for (std::thread& w : workers) w.join();
    throw;
  }
  render_band(0, H / threads);
  for (std::thread& w : workers) w.join();
}

}  // namespace tracepick::rendering
