#include "tracepick/perception/image_io.h"

#include <fstream>

#include <gtest/gtest.h>

#include "scratch_dir.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

using testing::ScratchDir;

DepthImage Ramp(int w, int h) {
  DepthImage d(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) d.set(u, v, 0.3f + 0.00123f * u + 0.0101f * v);
  d.set(2, 1, 0.0f);  // a hole
  return d;
}

TEST(ImageIoTest, DepthPngRoundTripsToTheMillimetre) {
  ScratchDir dir("image_io_png");
  const DepthImage d = Ramp(37, 11);
  WriteDepthPng(d, dir / "d.png");
  const DepthImage r = ReadDepthPng(dir / "d.png");
  ASSERT_EQ(r.width(), 37);
  ASSERT_EQ(r.height(), 11);
  for (int v = 0; v < 11; ++v)
    for (int u = 0; u < 37; ++u) {
      // Quantized to the nearest millimetre: error <= 0.5 mm.
      EXPECT_NEAR(r(u, v), d(u, v), 0.0005 + 1e-6) << u << ", " << v;
      EXPECT_FLOAT_EQ(r(u, v), std::round(d(u, v) * 1000.0f) / 1000.0f);
    }
  EXPECT_EQ(r(2, 1), 0.0f);  // holes stay holes
  EXPECT_EQ(ReadDepthImageSize(dir / "d.png"), Eigen::Vector2i(37, 11));
  // Another depth unit (D400 "depth units" can be 100 um).
  WriteDepthPng(d, dir / "d100.png", 0.0001);
  EXPECT_NEAR(ReadDepthPng(dir / "d100.png", 0.0001)(5, 5), d(5, 5), 0.00005 + 1e-6);
}

TEST(ImageIoTest, DepthPngRejectsWhatItCannotStore) {
  ScratchDir dir("image_io_bad");
  DepthImage far(2, 2, 70.0f);
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteDepthPng(far, dir / "far.png"), std::runtime_error,
                                  "far.png: depth 70 m at pixel (0, 0) exceeds the 16-bit range");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadDepthPng(dir / "missing.png"), std::runtime_error,
                                  "missing.png: cannot open file");
  std::ofstream(dir / "junk.png") << "not a png";
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadDepthPng(dir / "junk.png"), std::runtime_error,
                                  "junk.png: cannot decode image");
  ColorImage c(4, 4, {10, 20, 30});
  WriteColorImage(c, dir / "color.png");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadDepthPng(dir / "color.png"), std::runtime_error,
                                  "color.png: depth PNG must be 16-bit single channel");
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteDepth(far, dir / "x.bmp"), std::runtime_error,
                                  "x.bmp: unknown depth file extension '.bmp'");
}

TEST(ImageIoTest, DepthNpyIsLossless) {
  ScratchDir dir("image_io_npy");
  const DepthImage d = Ramp(13, 7);
  WriteDepth(d, dir / "d.npy");
  const DepthImage r = ReadDepth(dir / "d.npy");
  EXPECT_EQ(r.data(), d.data());
  EXPECT_EQ(ReadDepthImageSize(dir / "d.npy"), Eigen::Vector2i(13, 7));
  // The header is what numpy writes: magic, v1.0, 64-byte aligned dict.
  std::ifstream in(dir / "d.npy", std::ios::binary);
  std::string head(128, '\0');
  in.read(&head[0], 128);
  EXPECT_EQ(head.substr(1, 5), "NUMPY");
  EXPECT_NE(head.find("'descr': '<f4', 'fortran_order': False, 'shape': (7, 13), }"),
            std::string::npos);
  const auto newline = head.find('\n');
  ASSERT_NE(newline, std::string::npos);
  EXPECT_EQ((newline + 1) % 64, 0u);
  FloatImage f = FloatImage::Constant(3, 2, -1.5f);
  WriteFloatImageNpy(f, dir / "f.npy");
  EXPECT_EQ(ReadFloatImageNpy(dir / "f.npy"), f);
  // Negative depths are refused on reading as depth.
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadDepthNpy(dir / "f.npy"), std::runtime_error,
                                  "f.npy: depth -1.5 at pixel (0, 0) is not a finite depth");
}

TEST(ImageIoTest, ColorPngRoundTripsInRgbOrder) {
  ScratchDir dir("image_io_color");
  ColorImage c(5, 3);
  c.set(1, 2, {255, 0, 7});
  c.set(4, 0, {1, 2, 3});
  WriteColorImage(c, dir / "c.png");
  const ColorImage r = ReadColorImage(dir / "c.png");
  EXPECT_EQ(r.data(), c.data());
  EXPECT_EQ(r.at(1, 2), (Rgb{255, 0, 7}));
  FloatImage q = FloatImage::Zero(2, 2);
  q(0, 1) = 1.0f;
  WriteFloatImagePng(q, dir / "q.png");
  const ColorImage g = ReadColorImage(dir / "q.png");
  EXPECT_EQ(g.at(1, 0), (Rgb{255, 255, 255}));
  EXPECT_EQ(g.at(0, 0), (Rgb{0, 0, 0}));
}

}  // namespace
}  // namespace tracepick::perception
