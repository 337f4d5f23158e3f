#include "tracepick/apps/tracepick/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace tracepick::apps {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--";
  const auto total = static_cast<long long>(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%lld:%02lld:%02lld", total / 3600, (total / 60) % 60, total % 60);
  return buffer;
}

std::string FormatProgress(std::int64_t done, std::int64_t total, double elapsed_s, int bar_width,
                           const std::string& unit) {
  const double fraction = total > 0 ? std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0) : 1.0;
  const int width = std::max(0, bar_width);
  const int filled = static_cast<int>(fraction * width);
  std::string text = "[" + std::string(filled, '#') + std::string(width - filled, '-') + "]";

  const int digits = static_cast<int>(std::to_string(std::max<std::int64_t>(total, 0)).size());
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), " %*lld/%lld %5.1f%%", digits, static_cast<long long>(done),
                static_cast<long long>(std::max<std::int64_t>(total, 0)), fraction * 100.0);
  text += buffer;

  const bool timed = done > 0 && elapsed_s > 0.0 && std::isfinite(elapsed_s);
  if (timed) {
    std::snprintf(buffer, sizeof(buffer), "  %.1f %s/s", static_cast<double>(done) / elapsed_s, unit.c_str());
  } else {
    std::snprintf(buffer, sizeof(buffer), "  -- %s/s", unit.c_str());
  }
  text += buffer;
  if (fraction >= 1.0) {
    text += "  in " + FormatDuration(elapsed_s);
  } else if (timed) {
    const double rate = static_cast<double>(done) / elapsed_s;
    text += "  ETA " + FormatDuration(static_cast<double>(total - done) / rate);
  } else {
    text += "  ETA --:--";
  }
  return text;
}

ProgressBar::ProgressBar(std::ostream& out, std::int64_t total, Options options)
    : out_(&out), total_(total), options_(std::move(options)), start_(std::chrono::steady_clock::now()) {}

bool ProgressBar::IsTerminal(std::FILE* stream) { return stream != nullptr && ::isatty(::fileno(stream)) == 1; }

double ProgressBar::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::Update(std::int64_t done) { Update(done, elapsed_s()); }

void ProgressBar::Update(std::int64_t done, double elapsed_s) {
  if (finished_) return;
  done_ = done;
  const bool complete = total_ <= 0 || done >= total_;
  if (options_.interactive) {
    if (complete || last_draw_s_ < 0.0 || elapsed_s - last_draw_s_ >= options_.redraw_interval_s) {
      Print(done, elapsed_s);
      last_draw_s_ = elapsed_s;
    }
  } else {
    const int decile = total_ > 0 ? static_cast<int>(std::min<std::int64_t>(10, done * 10 / total_)) : 10;
    if (decile > last_decile_ && decile > 0) {
      Print(done, elapsed_s);
      last_decile_ = decile;
    }
  }
  if (complete) printed_final_ = true;
}

void ProgressBar::Finish() { Finish(elapsed_s()); }

void ProgressBar::Finish(double elapsed_s) {
  if (finished_) return;
  if (!printed_final_) {
    Print(done_, elapsed_s);
    printed_final_ = true;
  }
  if (options_.interactive) *out_ << "\n";
  out_->flush();
  finished_ = true;
}

void ProgressBar::Print(std::int64_t done, double elapsed_s) {
  const std::string prefix = options_.label.empty() ? "" : options_.label + " ";
  std::string line = prefix + FormatProgress(done, total_, elapsed_s, options_.bar_width, options_.unit);
  if (!status_.empty()) line += "  " + status_;
  if (options_.interactive) {
    *out_ << "\r" << line << "\x1b[K";  // clear what a longer previous line left
  } else {
    *out_ << line << "\n";
  }
  out_->flush();
}

}  // namespace tracepick::apps
