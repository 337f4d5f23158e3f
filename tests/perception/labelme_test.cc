#include "tracepick/perception/dataset/labelme.h"

#include <fstream>

#include <gtest/gtest.h>

#include "scratch_dir.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

using testing::ScratchDir;

// Thesis fig. 3.4 verbatim (with the figure's missing outer braces).
constexpr const char* kThesisFigure = R"({
"version": "4.5.10",
"flags": {},
"shapes": [
  {
    "label": "suctionL",
    "points": [
      [
        630.6774193548387,
        429.51612903225805
      ]
    ],
    "group_id": 0,
    "shape_type": "point",
    "flags": {}
  },
  {
    "label": "graspO",
    "points": [
      [
        577.4516129032259,
        373.06451612903226
      ],
      [
        701.6451612903226,
        387.5806451612903
      ]
    ],
    "group_id": null,
    "shape_type": "line",
    "flags": {}
  }
],
"imagePath": "..\\Color\\0000_image.png",
"imageData": null,
"imageHeight": 720,
"imageWidth": 1280
})";

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  EXPECT_NE(k, std::string::npos) << from;
  return s.replace(k, from.size(), to);
}

TEST(LabelMeTest, ReadsTheThesisFigure) {
  ScratchDir dir("labelme_read");
  const std::string path = dir / "0000_image.json";
  WriteText(path, kThesisFigure);
  const LabelMeFile f = ReadLabelMe(path);
  EXPECT_EQ(f.version, "4.5.10");
  EXPECT_EQ(f.image_path, "..\\Color\\0000_image.png");
  EXPECT_EQ(f.image_width, 1280);
  EXPECT_EQ(f.image_height, 720);
  ASSERT_EQ(f.shapes.size(), 2u);
  EXPECT_EQ(f.shapes[0].label, LabelKind::kSuctionL);
  EXPECT_EQ(f.shapes[0].points[0], Eigen::Vector2d(630.6774193548387, 429.51612903225805));
  EXPECT_EQ(f.shapes[0].group_id, 0);
  EXPECT_EQ(f.shapes[1].label, LabelKind::kGraspO);
  EXPECT_FALSE(f.shapes[1].group_id.has_value());
  EXPECT_EQ(f.shapes[1].points[1], Eigen::Vector2d(701.6451612903226, 387.5806451612903));
  EXPECT_EQ(f.SuctionShapes().size(), 1u);
  EXPECT_EQ(f.GraspShapes().size(), 1u);
  // Backslashes resolve against the JSON's folder.
  EXPECT_EQ(ResolveLabelMeImagePath(path, f),
            (std::filesystem::path(dir.path()).parent_path() / "Color" / "0000_image.png").string());
}

TEST(LabelMeTest, WriteThenReadIsEqualAndKeepsTheFigureLayout) {
  ScratchDir dir("labelme_roundtrip");
  LabelMeFile f;
  f.image_path = "..\\Color\\0007_image.png";
  f.image_width = 640;
  f.image_height = 480;
  f.flags_json = R"({"checked":true})";
  for (LabelKind k : {LabelKind::kSuctionL, LabelKind::kSuctionM, LabelKind::kSuctionS}) {
    LabelMeShape s;
    s.label = k;
    s.points = {{100.125 + static_cast<int>(k), 1.0 / 3.0}};
    s.group_id = static_cast<int>(k);
    f.shapes.push_back(s);
  }
  for (LabelKind k : {LabelKind::kGraspI, LabelKind::kGraspO}) {
    LabelMeShape s;
    s.label = k;
    s.points = {{0.0, 0.0}, {640.0, 480.0}};  // the canvas corners are inside
    s.flags_json = R"({"note":"x"})";
    f.shapes.push_back(s);
  }
  const std::string path = dir / "a.json";
  WriteLabelMe(f, path);
  EXPECT_EQ(ReadLabelMe(path), f);
  // Same keys and order as the figure.
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at = 0;
  for (const char* key : {"\"version\"", "\"shapes\"", "\"label\"", "\"points\"",
                          "\"group_id\"", "\"shape_type\"", "\"imagePath\"",
                          "\"imageData\": null", "\"imageHeight\"", "\"imageWidth\""}) {
    const auto k = text.find(key, at);
    ASSERT_NE(k, std::string::npos) << key << " after offset " << at << " in\n" << text;
    at = k;
  }
  EXPECT_NE(text.find("\"..\\\\Color\\\\0007_image.png\""), std::string::npos) << text;
  // And the thesis figure survives read -> write -> read.
  WriteText(dir / "fig.json", kThesisFigure);
  const LabelMeFile fig = ReadLabelMe(dir / "fig.json");
  WriteLabelMe(fig, dir / "fig2.json");
  EXPECT_EQ(ReadLabelMe(dir / "fig2.json"), fig);
}

TEST(LabelMeTest, BadFilesNameFileAndField) {
  ScratchDir dir("labelme_bad");
  const std::string path = dir / "bad.json";
  struct Case {
    std::string text, message;
  };
  const std::string fig = kThesisFigure;
  const std::vector<Case> cases = {
      {"{\"version\": \"4.5.10\", \"shapes\": [", "bad.json: JSON: malformed"},
      {Replace(fig, "\"suctionL\"", "\"suctionXL\""),
       "bad.json: shapes[0].label: unknown label 'suctionXL' (known: suctionL, suctionM, "
       "suctionS, graspI, graspO)"},
      {Replace(fig, "630.6774193548387", "1290.5"),
       "bad.json: shapes[0].points[0]: point (1290.5, 429.516129) lies outside the 1280 x 720 "
       "image"},
      {Replace(fig, "429.51612903225805", "-3"), "shapes[0].points[0]: point (630.6774194, -3)"},
      {Replace(fig, "\"shape_type\": \"point\"", "\"shape_type\": \"line\""),
       "bad.json: shapes[0].shape_type: label 'suctionL' must be a 'point', got \"line\""},
      {Replace(fig, "\"shape_type\": \"line\"", "\"shape_type\": \"polygon\""),
       "shapes[1].shape_type: label 'graspO' must be a 'line'"},
      {Replace(fig, "\"imageWidth\": 1280", "\"imageWidth\": \"wide\""),
       "bad.json: imageWidth: must be an integer"},
      {Replace(fig, "\"imagePath\": \"..\\\\Color\\\\0000_image.png\",", ""),
       "bad.json: imagePath: missing"},
      {Replace(fig, "\"imageData\": null", "\"imageData\": \"iVBOR\""),
       "bad.json: imageData: must be null"},
      {Replace(fig, "[\n        630.6774193548387,\n        429.51612903225805\n      ]",
               "[630, 429], [1, 1]"),
       "shapes[0].points: label 'suctionL' (point) needs 1 point(s), got 2"},
  };
  for (const Case& c : cases) {
    WriteText(path, c.text);
    TRACEPICK_EXPECT_THROWS_MESSAGE(ReadLabelMe(path), std::runtime_error, c.message);
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadLabelMe(dir / "none.json"), std::runtime_error,
                                  "none.json: file: cannot open");
  // Writing validates too.
  LabelMeFile f;
  f.image_path = "x.png";
  f.image_width = 10;
  f.image_height = 10;
  LabelMeShape s;
  s.label = LabelKind::kGraspI;
  s.points = {{1, 1}};
  f.shapes.push_back(s);
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteLabelMe(f, dir / "w.json"), std::runtime_error,
                                  "w.json: shapes[0].points: label 'graspI' (line) needs 2");
}

TEST(LabelMeTest, MissingImageNamesImagePath) {
  ScratchDir dir("labelme_image");
  std::filesystem::create_directories(dir / "Label");
  const std::string path = dir / "Label/0000_image.json";
  WriteText(path, kThesisFigure);
  const LabelMeFile f = ReadLabelMe(path);
  TRACEPICK_EXPECT_THROWS_MESSAGE(CheckLabelMeImage(path, f), std::runtime_error,
                                  "0000_image.json: imagePath: image '");
  std::filesystem::create_directories(dir / "Color");
  WriteText(dir / "Color/0000_image.png", "x");
  EXPECT_NO_THROW(CheckLabelMeImage(path, f));
}

}  // namespace
}  // namespace tracepick::perception
