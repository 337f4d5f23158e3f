#include "tracepick/apps/tracepick/simulate_report.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;
using diagrams::PickTrialRecord;

PickTrialRecord Trial(const std::string& policy, std::uint64_t seed, std::int64_t i, const std::string& part,
                      const std::string& gripper, bool success, const std::string& cause, double cycle_time) {
  PickTrialRecord r;
  r.trial = i;
  r.seed = DeriveSeed(seed, static_cast<std::uint64_t>(i));
  r.policy = policy;
  r.part = part;
  r.gripper = gripper;
  r.success = success;
  r.cause = success ? "ok" : cause;
  r.message = success ? "placed" : "failed: " + cause;
  r.cycle_time_s = cycle_time;
  return r;
}

// fcn: 8 of 10 (50 s in all: MPPH 576, MTBF 4, MTTR 9 s); pen: 3 of 5.
ReportRun FcnRun() {
  std::vector<PickTrialRecord> r = {
      Trial("fcn", 7, 0, "flange", "suction_M", true, "", 3.0),
      Trial("fcn", 7, 1, "flange", "suction_M", true, "", 3.0),
      Trial("fcn", 7, 2, "flange", "suction_M", true, "", 5.0),
      Trial("fcn", 7, 3, "flange", "jaw", true, "", 5.0),
      Trial("fcn", 7, 4, "flange", "suction_M", false, "seal_not_achieved", 10.0),
      Trial("fcn", 7, 5, "flange", "jaw", true, "", 3.0),
      Trial("fcn", 7, 6, "shaft", "jaw", true, "", 3.0),
      Trial("fcn", 7, 7, "shaft", "suction_M", true, "", 5.0),
      Trial("fcn", 7, 8, "shaft", "suction_M", true, "", 5.0),
      Trial("fcn", 7, 9, "shaft", "none", false, "no_ik", 8.0)};
  return {diagrams::Summarize(r, "fcn", 7, "0.9.0"), r};
}

ReportRun PenRun(const std::string& odd_part = "shaft") {
  std::vector<PickTrialRecord> r = {Trial("pen", 7, 0, "flange", "suction_L", true, "", 4.0),
                                    Trial("pen", 7, 1, odd_part, "suction_L", false, "part_dropped", 6.0),
                                    Trial("pen", 7, 2, "flange", "suction_L", true, "", 4.0),
                                    Trial("pen", 7, 3, odd_part, "suction_L", false, "seal_not_achieved", 6.0),
                                    Trial("pen", 7, 4, "flange", "suction_L", true, "", 4.0)};
  return {diagrams::Summarize(r, "pen", 7, "0.9.0"), r};
}

perception::DepthImage TestDepth() {
  // 160 x 120: a plane sloping from 0.8 m (left) to 1.0 m (right), a near box, a hole.
  perception::DepthImage depth(160, 120);
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) depth.set(u, v, 0.8f + 0.2f * u / 159.0f);
  for (int v = 20; v < 40; ++v)
    for (int u = 20; u < 40; ++u) depth.set(u, v, 0.6f);
  for (int v = 80; v < 100; ++v)
    for (int u = 100; u < 120; ++u) depth.set(u, v, 0.0f);
  return depth;
}

class SimulateReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("tracepick_report_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // TRACEPICK_KEEP_REPORT=1 keeps the scratch folder (report.html, shot.png) to look at.
  void TearDown() override {
    if (!HasFailure() && std::getenv("TRACEPICK_KEEP_REPORT") == nullptr) fs::remove_all(dir_);
  }
  fs::path WriteTestImage(const std::string& name, bool success) const {
    DepthAnnotation a;
    a.pen_pixel = Eigen::Vector2d(60, 60);
    a.predicted_pixel = Eigen::Vector2d(64, 58);
    a.success = success;
    a.label = "trial 4 flange suction_M";
    const fs::path path = dir_ / "images" / name;
    WriteAnnotatedDepthPng(path, TestDepth(), a);
    return path;
  }
  ReportImage Image(const fs::path& png, std::int64_t trial, bool success) const {
    return ReportImage{png, "fcn", trial, "flange", "suction_M", success, success ? "ok" : "seal_not_achieved"};
  }

  fs::path dir_;
};

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST_F(SimulateReportTest, ShowsTheHeadlineNumbersSideBySide) {
  ReportInput input;
  input.runs = {FcnRun(), PenRun()};
  input.command_line = "tracepick simulate --trials 10 --seed 7";
  const std::string html = RenderPickReport(input);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_TRUE(Contains(html, "80.0&nbsp;%"));               // fcn success rate
  EXPECT_TRUE(Contains(html, "60.0&nbsp;%"));               // pen success rate
  EXPECT_TRUE(Contains(html, "95&nbsp;% CI 49.0&#8211;94.3&nbsp;%"));  // Wilson 8/10
  EXPECT_TRUE(Contains(html, ">576.0<"));                   // fcn MPPH = 3600 x 8 / 50
  EXPECT_TRUE(Contains(html, ">450.0<"));                   // pen MPPH = 3600 x 3 / 24
  EXPECT_TRUE(Contains(html, "<td>4.0</td>"));              // fcn MTBF
  EXPECT_TRUE(Contains(html, "<td>1.5</td>"));              // pen MTBF
  EXPECT_TRUE(Contains(html, "9.00&nbsp;s"));               // fcn MTTR
  EXPECT_TRUE(Contains(html, "5.00&nbsp;s"));               // fcn mean cycle time
  EXPECT_TRUE(Contains(html, "83.3&nbsp;% (5/6)"));         // fcn per part: flange
  EXPECT_TRUE(Contains(html, "0.0&nbsp;% (0/2)"));          // pen per part: shaft
  EXPECT_TRUE(Contains(html, "seal_not_achieved"));
  EXPECT_TRUE(Contains(html, "part_dropped"));
  EXPECT_TRUE(Contains(html, "suction_L"));
  EXPECT_TRUE(Contains(html, "tracepick simulate --policy fcn --seed 7 --trial 4"));  // replay of a failure
  EXPECT_TRUE(Contains(html, "tracepick simulate --trials 10 --seed 7"));
  EXPECT_TRUE(Contains(html, std::string("fill=\"") + kReportColors[0] + "\""));
  EXPECT_TRUE(Contains(html, std::string("fill=\"") + kReportColors[1] + "\""));
  EXPECT_TRUE(Contains(html, "cycle time histogram of pen"));
  EXPECT_FALSE(Contains(html, "nan")) << "no NaN may reach the page";
}

TEST_F(SimulateReportTest, ShowsThePairedComparisonOnlyWhenGiven) {
  ReportInput input;
  input.runs = {FcnRun(), PenRun()};
  EXPECT_FALSE(Contains(RenderPickReport(input), "Paired comparison"));
  input.comparisons = {ComparePolicies("fcn", FcnRun().records, "pen", PenRun().records)};
  const std::string html = RenderPickReport(input);
  EXPECT_TRUE(Contains(html, "<h2>Paired comparison</h2>"));
  EXPECT_TRUE(Contains(html, "<td>fcn vs pen</td><td>5</td>")) << "trials 0-4 are in both runs";
  EXPECT_TRUE(Contains(html, "McNemar"));
}

TEST_F(SimulateReportTest, NoFailureShowsCensoredMtbf) {
  std::vector<PickTrialRecord> r = {Trial("analytic", 3, 0, "flange", "jaw", true, "", 2.0),
                                    Trial("analytic", 3, 1, "flange", "jaw", true, "", 2.0)};
  ReportInput input;
  input.runs = {{diagrams::Summarize(r, "analytic", 3, "v"), r}};
  const std::string html = RenderPickReport(input);
  EXPECT_TRUE(Contains(html, "&#8805;&nbsp;2.0"));
  EXPECT_TRUE(Contains(html, "No trial failed."));
  EXPECT_TRUE(Contains(html, ">1800.0<"));
}

TEST_F(SimulateReportTest, EscapesUserText) {
  ReportInput input;
  input.runs = {FcnRun(), PenRun("<script>alert('x')</script>")};
  input.runs[1].records[1].message = "gripper said \"<b>no</b>\" & gave up";
  input.title = "Bin <3 & co";
  input.command_line = "tracepick simulate --parts '<img src=x>'";
  const std::string html = RenderPickReport(input);
  EXPECT_FALSE(Contains(html, "<script")) << "the page has no script at all; a part name must not add one";
  EXPECT_FALSE(Contains(html, "<img src=x>"));
  EXPECT_FALSE(Contains(html, "<b>no</b>"));
  EXPECT_TRUE(Contains(html, "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"));
  EXPECT_TRUE(Contains(html, "gripper said &quot;&lt;b&gt;no&lt;/b&gt;&quot; &amp; gave up"));
  EXPECT_TRUE(Contains(html, "<title>Bin &lt;3 &amp; co</title>"));
}

TEST_F(SimulateReportTest, IsSelfContainedAndEmbedsImages) {
  ReportInput input;
  input.runs = {FcnRun()};
  // Graphviz writes namespaces and a DTD with http:// addresses: they must not show in the page.
  input.diagram_svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
      "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"100\" height=\"40\"><rect width=\"100\" height=\"40\" fill=\"#dddddd\"/></svg>";
  const fs::path png = WriteTestImage("trial_4.png", false);
  input.images = {Image(png, 4, false)};
  const std::string html = RenderPickReport(input);
  EXPECT_FALSE(Contains(html, "http://"));
  EXPECT_FALSE(Contains(html, "https://"));
  EXPECT_FALSE(Contains(html, "<link"));
  EXPECT_FALSE(Contains(html, "src=\"/")) << "no file references";
  EXPECT_TRUE(Contains(html, "data:image/png;base64,iVBORw0KGgo"));  // the PNG signature, base64
  EXPECT_TRUE(Contains(html, "data:image/svg+xml;base64,"));
  EXPECT_TRUE(Contains(html, "fcn trial 4</b>"));
  EXPECT_TRUE(Contains(html, "<span class=\"fail\">seal_not_achieved</span>"));

  // The embedding is exact base64 (padding included).
  for (const auto& [bytes, expected] : std::vector<std::pair<std::string, std::string>>{
           {"a", "iVBORw0KGgph\""}, {"ab", "iVBORw0KGgphYg==\""}, {"abc", "iVBORw0KGgphYmM=\""}}) {
    const fs::path fake = dir_ / ("fake_" + bytes + ".png");
    std::ofstream(fake, std::ios::binary) << "\x89PNG\r\n\x1a\n" << bytes;
    input.images = {Image(fake, 1, true)};
    EXPECT_TRUE(Contains(RenderPickReport(input), "base64," + expected)) << bytes;
  }
}

TEST_F(SimulateReportTest, BadInputIsNamed) {
  ReportInput input;
  TRACEPICK_EXPECT_THROWS_MESSAGE(RenderPickReport(input), std::invalid_argument, "no runs");
  input.runs = {FcnRun()};
  input.diagram_svg = "digraph { a -> b }";
  TRACEPICK_EXPECT_THROWS_MESSAGE(RenderPickReport(input), std::invalid_argument, "diagram_svg holds no <svg>");
  input.diagram_svg.clear();
  input.images = {Image(dir_ / "missing.png", 2, true)};
  TRACEPICK_EXPECT_THROWS_MESSAGE(RenderPickReport(input), std::runtime_error, "missing.png");
  std::ofstream(dir_ / "text.png") << "hello";
  input.images = {Image(dir_ / "text.png", 2, true)};
  TRACEPICK_EXPECT_THROWS_MESSAGE(RenderPickReport(input), std::runtime_error, "is not a PNG");
  PickTrialRecord no_image;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReportImageOf(no_image, dir_), std::invalid_argument, "has no image");
  no_image.image = "images/t.png";
  EXPECT_EQ(ReportImageOf(no_image, dir_).png, dir_ / "images/t.png");
}

TEST_F(SimulateReportTest, WritesTheReportFile) {
  ReportInput input;
  input.runs = {FcnRun()};
  WritePickReport(dir_ / "report.html", input);
  std::ifstream in(dir_ / "report.html");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), RenderPickReport(input));
  TRACEPICK_EXPECT_THROWS_MESSAGE(WritePickReport(dir_ / "no" / "such" / "dir" / "r.html", input), std::runtime_error,
                                  "cannot write the report");
}

// ------------------------------------------------------------------------------- depth PNG

cv::Vec3b Rgb(const std::array<int, 3>& rgb) {
  return cv::Vec3b(static_cast<uchar>(rgb[2]), static_cast<uchar>(rgb[1]), static_cast<uchar>(rgb[0]));
}

int CountNear(const cv::Mat& image, cv::Rect window, const std::function<bool(const cv::Vec3b&)>& test) {
  window &= cv::Rect(0, 0, image.cols, image.rows);
  int n = 0;
  for (int y = window.y; y < window.y + window.height; ++y)
    for (int x = window.x; x < window.x + window.width; ++x) n += test(image.at<cv::Vec3b>(y, x)) ? 1 : 0;
  return n;
}

bool Magenta(const cv::Vec3b& p) { return p[0] > 200 && p[2] > 200 && p[1] < 90; }
bool White(const cv::Vec3b& p) { return p[0] > 235 && p[1] > 235 && p[2] > 235; }

TEST_F(SimulateReportTest, AnnotatedDepthPngHasSizeBorderAndMarks) {
  const fs::path ok = WriteTestImage("ok.png", true);
  const cv::Mat image = cv::imread(ok.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 160);
  EXPECT_EQ(image.rows, 120);
  for (const cv::Point p : {cv::Point(0, 0), cv::Point(159, 119), cv::Point(80, 0), cv::Point(0, 60),
                            cv::Point(159, 60), cv::Point(80, 119)}) {
    EXPECT_EQ(image.at<cv::Vec3b>(p), Rgb(kSuccessRgb)) << "border at " << p;
  }
  // Pen: a white cross at (60, 60); suction prediction: a magenta circle around (64, 58).
  EXPECT_GT(CountNear(image, cv::Rect(52, 52, 18, 18), White), 6);
  EXPECT_GT(CountNear(image, cv::Rect(54, 48, 22, 22), Magenta), 6);
  EXPECT_EQ(CountNear(image, cv::Rect(10, 60, 30, 50), Magenta), 0) << "nothing drawn elsewhere";
  // The hole is black; the near box is warm (red), the far right cold (blue-ish).
  EXPECT_EQ(image.at<cv::Vec3b>(90, 110), cv::Vec3b(0, 0, 0));
  const cv::Vec3b near = image.at<cv::Vec3b>(30, 30), far = image.at<cv::Vec3b>(60, 150);
  EXPECT_GT(near[2], near[0]) << "near = warm";
  EXPECT_GT(far[0], far[2]) << "far = cold";

  const fs::path failed = WriteTestImage("failed.png", false);
  const cv::Mat red = cv::imread(failed.string(), cv::IMREAD_COLOR);
  EXPECT_EQ(red.at<cv::Vec3b>(119, 80), Rgb(kFailureRgb));
}

TEST_F(SimulateReportTest, AnnotatedDepthPngDrawsAJawBarAndScales) {
  DepthAnnotation a;
  a.predicted_pixel = Eigen::Vector2d(80, 60);
  a.jaw_angle = 0.0;  // closing along +u
  a.jaw_width_px = 40;
  a.scale = 2;
  const fs::path path = dir_ / "jaw.png";
  WriteAnnotatedDepthPng(path, TestDepth(), a);
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 240);
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), Rgb(kFailureRgb));
  // Fingers across the closing line at u = 60 and u = 100 (x 2 in the output): vertical strokes.
  const int cy = 121;
  EXPECT_GT(CountNear(image, cv::Rect(117, cy - 12, 8, 6), Magenta), 4) << "left finger above the line";
  EXPECT_GT(CountNear(image, cv::Rect(197, cy + 6, 8, 6), Magenta), 4) << "right finger below the line";
  EXPECT_EQ(CountNear(image, cv::Rect(150, cy - 14, 20, 6), Magenta), 0) << "no finger in the middle";

  a.predicted_pixel = Eigen::Vector2d(1e15, -1e15);  // far outside: clipped, not undefined
  a.pen_pixel = Eigen::Vector2d(-3, 500);
  WriteAnnotatedDepthPng(dir_ / "outside.png", TestDepth(), a);
  EXPECT_EQ(cv::imread((dir_ / "outside.png").string()).cols, 320);

  perception::DepthImage flat(8, 8, 0.5f);  // one depth only: no division by zero
  WriteAnnotatedDepthPng(dir_ / "flat.png", flat, {});
  EXPECT_EQ(cv::imread((dir_ / "flat.png").string()).cols, 8);
}

TEST_F(SimulateReportTest, AnnotatedDepthPngRejectsBadInput) {
  DepthAnnotation a;
  a.pen_pixel = Eigen::Vector2d(std::nan(""), 3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteAnnotatedDepthPng(dir_ / "x.png", TestDepth(), a), std::invalid_argument,
                                  "pen_pixel");
  a = {};
  a.predicted_pixel = Eigen::Vector2d(5, 5);
  a.jaw_angle = 0.3;
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteAnnotatedDepthPng(dir_ / "x.png", TestDepth(), a), std::invalid_argument,
                                  "jaw_width_px > 0");
  a = {};
  a.scale = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteAnnotatedDepthPng(dir_ / "x.png", TestDepth(), a), std::invalid_argument,
                                  "scale must be in 1..8");
  std::ofstream(dir_ / "file") << "x";
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteAnnotatedDepthPng(dir_ / "file" / "x.png", TestDepth(), {}),
                                  std::runtime_error, "cannot write the depth image");
}

// ------------------------------------------------------------------------------- screenshot

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The page as a person sees it: rendered by headless Chromium, the screenshot must show the
// charts (their bar colours) and be far from blank.
TEST_F(SimulateReportTest, RendersInHeadlessChromium) {
  const std::string chromium = TRACEPICK_CHROMIUM;
  ASSERT_TRUE(!chromium.empty() && chromium.find("NOTFOUND") == std::string::npos && fs::exists(chromium))
      << "Chromium was not found when CMake configured this build (looked for chromium, chromium-browser). "
         "Run scripts/install_deps.sh (it installs the Debian package chromium; CI does) and reconfigure.";
  ReportInput input;
  input.runs = {FcnRun(), PenRun()};
  input.command_line = "tracepick simulate --trials 10 --seed 7";
  input.diagram_svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"60\"><rect width=\"200\" height=\"60\" "
      "fill=\"#dddddd\"/><text x=\"10\" y=\"35\">pick diagram</text></svg>";
  input.images = {Image(WriteTestImage("a.png", true), 0, true), Image(WriteTestImage("b.png", false), 4, false)};
  const fs::path html = dir_ / "report.html";
  WritePickReport(html, input);

  const fs::path shot = dir_ / "shot.png", log = dir_ / "chromium.log";
  // Chromium writes a profile: keep it (and HOME) in the scratch folder.
  const std::string command = "HOME=" + Quote(dir_.string()) + " timeout 100 " + Quote(chromium) +
                              " --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" +
                              Quote((dir_ / "profile").string()) + " --screenshot=" + Quote(shot.string()) +
                              " --window-size=1280,2000 " + Quote("file://" + html.string()) + " > " +
                              Quote(log.string()) + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log_in(log);
  std::stringstream log_text;
  log_text << log_in.rdbuf();
  ASSERT_EQ(status, 0) << command << "\n" << log_text.str();
  ASSERT_TRUE(fs::exists(shot)) << log_text.str();

  const cv::Mat image = cv::imread(shot.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 1280);
  EXPECT_EQ(image.rows, 2000);
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0) << "the screenshot looks blank";
  std::set<int> colours;
  for (int y = 0; y < image.rows; y += 2)
    for (int x = 0; x < image.cols; x += 2) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      colours.insert((p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4));
    }
  EXPECT_GT(colours.size(), 40u) << "too few distinct colours for a page of charts and images";
  // The bars of both policies are on screen (far more pixels than the 12 px legend swatches).
  for (size_t run = 0; run < 2; ++run) {
    const unsigned rgb = static_cast<unsigned>(std::stoul(std::string(kReportColors[run]).substr(1), nullptr, 16));
    const cv::Vec3b bar(rgb & 255, (rgb >> 8) & 255, rgb >> 16);
    int bar_pixels = 0;
    for (int y = 0; y < image.rows; ++y)
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
        bar_pixels += std::abs(p[0] - bar[0]) <= 4 && std::abs(p[1] - bar[1]) <= 4 && std::abs(p[2] - bar[2]) <= 4;
      }
    EXPECT_GT(bar_pixels, 2000) << "bar colour " << kReportColors[run] << " of run " << run;
  }
  // The header band (dark) rendered at the top.
  const cv::Vec3b header = image.at<cv::Vec3b>(10, 640);
  EXPECT_LT(header[0] + header[1] + header[2], 3 * 90) << "the dark header is missing";
}

}  // namespace
}  // namespace tracepick::apps
