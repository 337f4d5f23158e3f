#include "tracepick/apps/tracepick/progress_bar.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace tracepick::apps {
namespace {

TEST(ProgressBarTest, FormatsTheStart) {
  EXPECT_EQ(FormatProgress(0, 200, 0.0), "[------------------------------]   0/200   0.0%  -- trials/s  ETA --:--");
}

TEST(ProgressBarTest, FormatsCountPercentRateAndEta) {
  // 50 of 200 in 2 s: 25/s, 150 left -> 6 s.
  EXPECT_EQ(FormatProgress(50, 200, 2.0, 20), "[#####---------------]  50/200  25.0%  25.0 trials/s  ETA 0:00:06");
  EXPECT_EQ(FormatProgress(1, 4, 0.5, 4, "picks"), "[#---] 1/4  25.0%  2.0 picks/s  ETA 0:00:01");
  EXPECT_EQ(FormatProgress(1, 100000, 1.0, 0), "[]      1/100000   0.0%  1.0 trials/s  ETA 27:46:39");
}

TEST(ProgressBarTest, FormatsTheEndWithTheElapsedTime) {
  EXPECT_EQ(FormatProgress(200, 200, 65.5, 10), "[##########] 200/200 100.0%  3.1 trials/s  in 0:01:05");
  EXPECT_EQ(FormatProgress(0, 0, 0.0, 4), "[####] 0/0 100.0%  -- trials/s  in 0:00:00");
}

TEST(ProgressBarTest, FormatsDurations) {
  EXPECT_EQ(FormatDuration(0.0), "0:00:00");
  EXPECT_EQ(FormatDuration(59.99), "0:00:59");
  EXPECT_EQ(FormatDuration(3725.0), "1:02:05");
  EXPECT_EQ(FormatDuration(-1.0), "--:--");
  EXPECT_EQ(FormatDuration(std::numeric_limits<double>::infinity()), "--:--");
}

int CountLines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// Not a terminal: one full line per 10 %, whatever the update rate.
TEST(ProgressBarTest, PrintsALineEveryTenPercentWhenNotATerminal) {
  std::ostringstream out;
  ProgressBar bar(out, 200, {"mc", "trials", false, 10, 0.1});
  for (int done = 1; done <= 200; ++done) bar.Update(done, done * 0.01);
  bar.Finish(2.0);
  const std::string text = out.str();
  EXPECT_EQ(CountLines(text), 10) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.substr(0, text.find('\n')), "mc [#---------]  20/200  10.0%  100.0 trials/s  ETA 0:00:01");
  EXPECT_NE(text.find("mc [##########] 200/200 100.0%  100.0 trials/s  in 0:00:02\n"), std::string::npos) << text;
}

TEST(ProgressBarTest, FinishReportsAnUnfinishedBatchOnce) {
  std::ostringstream out;
  ProgressBar bar(out, 100, {"", "trials", false, 4, 0.1});
  bar.Update(5, 1.0);  // below 10 %: nothing yet
  EXPECT_EQ(out.str(), "");
  bar.Finish(1.0);
  bar.Finish(2.0);
  EXPECT_EQ(out.str(), "[----]   5/100   5.0%  5.0 trials/s  ETA 0:00:19\n");
}

TEST(ProgressBarTest, ShowsTheStatusAfterTheEta) {
  std::ostringstream out;
  ProgressBar bar(out, 10, {"", "trials", false, 4, 0.1});
  bar.set_status("success 90.0 %");
  bar.Update(10, 2.0);
  EXPECT_EQ(out.str(), "[####] 10/10 100.0%  5.0 trials/s  in 0:00:02  success 90.0 %\n");
}

// A terminal: the line is redrawn in place, at most every redraw interval, and always at the end.
TEST(ProgressBarTest, RedrawsInPlaceOnATerminal) {
  std::ostringstream out;
  ProgressBar bar(out, 10, {"mc", "trials", true, 10, 0.1});
  bar.Update(1, 0.01);   // first: drawn
  bar.Update(2, 0.05);   // too soon: skipped
  bar.Update(3, 0.2);    // drawn
  bar.Update(10, 0.21);  // complete: drawn even though soon
  EXPECT_EQ(CountLines(out.str()), 0);
  bar.Finish(0.3);
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3) << text;
  EXPECT_EQ(text.find("2/10"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 1), "\n");
  EXPECT_NE(text.find("\rmc [##########] 10/10 100.0%  47.6 trials/s  in 0:00:00\x1b[K\n"), std::string::npos)
      << text;
}

}  // namespace
}  // namespace tracepick::apps
