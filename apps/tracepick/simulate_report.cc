#include "tracepick/apps/tracepick/simulate_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;
using diagrams::PickSummary;
using diagrams::PickTrialRecord;

// ----------------------------------------------------------------------------- text helpers

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string Percent(double rate) { return Fixed(100.0 * rate, 1) + "&nbsp;%"; }

std::string Color(size_t run) { return kReportColors[run % kReportColors.size()]; }

std::string Base64(const std::string& bytes) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += kTable[(n >> 6) & 63];
    out += kTable[n & 63];
  }
  if (i < bytes.size()) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("report: cannot read the image " + path.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// A label that fits the chart's label column.
std::string Shorten(const std::string& text, size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars - 1) + "\xE2\x80\xA6";  // U+2026
}

std::string PartName(const std::string& part) { return part.empty() ? "(none)" : part; }

std::string Replay(const PickSummary& s, std::int64_t trial) {
  return "tracepick simulate --policy " + s.policy + " --seed " + std::to_string(s.seed) + " --trial " +
         std::to_string(trial);
}

// ----------------------------------------------------------------------------- SVG charts

struct Series {
  std::string name;
  std::string color;
  std::vector<std::optional<double>> values;  // per category; empty: no bar
  std::vector<std::string> texts;             // shown after the bar (already HTML-safe)
};

constexpr int kChartWidth = 800;
constexpr int kLabelWidth = 180;
constexpr int kBarWidth = 470;

// Horizontal bars, one group per category, one bar per series, scaled to [0, max_value].
std::string HorizontalBars(const std::vector<std::string>& categories, const std::vector<Series>& series,
                           double max_value, const std::function<std::string(double)>& tick,
                           const std::string& label) {
  const int bar_h = series.size() > 1 ? 14 : 18, bar_gap = 3, group_gap = 12, top = 8, axis_h = 24;
  const int group_h = static_cast<int>(series.size()) * (bar_h + bar_gap) - bar_gap;
  const int height = top + static_cast<int>(categories.size()) * (group_h + group_gap) + axis_h;
  if (!(max_value > 0.0)) max_value = 1.0;
  std::ostringstream svg;
  svg << "<svg class=\"chart\" viewBox=\"0 0 " << kChartWidth << ' ' << height << "\" width=\"" << kChartWidth
      << "\" height=\"" << height << "\" role=\"img\" aria-label=\"" << Escape(label) << "\">";
  const int plot_bottom = height - axis_h;
  for (int k = 0; k <= 4; ++k) {
    const double x = kLabelWidth + kBarWidth * k / 4.0;
    svg << "<line x1=\"" << Fixed(x, 1) << "\" y1=\"" << top - 4 << "\" x2=\"" << Fixed(x, 1) << "\" y2=\""
        << plot_bottom << "\" class=\"grid\"/>";
    svg << "<text x=\"" << Fixed(x, 1) << "\" y=\"" << plot_bottom + 16 << "\" class=\"tick\" text-anchor=\"middle\">"
        << tick(max_value * k / 4.0) << "</text>";
  }
  for (size_t c = 0; c < categories.size(); ++c) {
    const int y0 = top + static_cast<int>(c) * (group_h + group_gap);
    svg << "<text x=\"" << kLabelWidth - 10 << "\" y=\"" << y0 + group_h / 2 + 5
        << "\" class=\"label\" text-anchor=\"end\"><title>" << Escape(categories[c]) << "</title>"
        << Escape(Shorten(categories[c], 24)) << "</text>";
    for (size_t s = 0; s < series.size(); ++s) {
      const int y = y0 + static_cast<int>(s) * (bar_h + bar_gap);
      const auto& value = series[s].values[c];
      if (!value) {
        svg << "<text x=\"" << kLabelWidth + 6 << "\" y=\"" << y + bar_h - 3 << "\" class=\"value\">&#8211;</text>";
        continue;
      }
      const double w = std::clamp(*value / max_value, 0.0, 1.0) * kBarWidth;
      svg << "<rect x=\"" << kLabelWidth << "\" y=\"" << y << "\" width=\"" << Fixed(w, 2) << "\" height=\"" << bar_h
          << "\" fill=\"" << series[s].color << "\"><title>" << Escape(series[s].name) << ": " << series[s].texts[c]
          << "</title></rect>";
      svg << "<text x=\"" << Fixed(kLabelWidth + w + 6, 2) << "\" y=\"" << y + bar_h - 3 << "\" class=\"value\">"
          << series[s].texts[c] << "</text>";
    }
  }
  svg << "<line x1=\"" << kLabelWidth << "\" y1=\"" << top - 4 << "\" x2=\"" << kLabelWidth << "\" y2=\""
      << plot_bottom << "\" class=\"axis\"/></svg>";
  return svg.str();
}

// A vertical histogram of `values` over [lo, hi] in `bins` bins, with the mean marked.
std::string Histogram(const std::vector<double>& values, double lo, double hi, int bins, const std::string& color,
                      const std::string& label) {
  const int width = kChartWidth, height = 184, left = 50, right = 20, top = 24, bottom = 28;
  const int plot_w = width - left - right, plot_h = height - top - bottom;
  std::vector<int> counts(static_cast<size_t>(bins), 0);
  for (const double v : values) {
    int b = static_cast<int>(std::floor((v - lo) / (hi - lo) * bins));
    counts[static_cast<size_t>(std::clamp(b, 0, bins - 1))]++;
  }
  const int max_count = std::max(1, *std::max_element(counts.begin(), counts.end()));
  std::ostringstream svg;
  svg << "<svg class=\"chart\" viewBox=\"0 0 " << width << ' ' << height << "\" width=\"" << width << "\" height=\""
      << height << "\" role=\"img\" aria-label=\"" << Escape(label) << "\">";
  const int y_bottom = top + plot_h;
  for (int k = 0; k <= 2; ++k) {
    const double y = y_bottom - plot_h * k / 2.0;
    svg << "<line x1=\"" << left << "\" y1=\"" << Fixed(y, 1) << "\" x2=\"" << left + plot_w << "\" y2=\""
        << Fixed(y, 1) << "\" class=\"grid\"/><text x=\"" << left - 6 << "\" y=\"" << Fixed(y + 4, 1)
        << "\" class=\"tick\" text-anchor=\"end\">" << Fixed(max_count * k / 2.0, max_count % 2 == 0 || k != 1 ? 0 : 1)
        << "</text>";
  }
  const double bin_w = static_cast<double>(plot_w) / bins;
  for (int b = 0; b < bins; ++b) {
    const double h = static_cast<double>(plot_h) * counts[static_cast<size_t>(b)] / max_count;
    svg << "<rect x=\"" << Fixed(left + b * bin_w + 1, 2) << "\" y=\"" << Fixed(y_bottom - h, 2) << "\" width=\""
        << Fixed(std::max(1.0, bin_w - 2), 2) << "\" height=\"" << Fixed(h, 2) << "\" fill=\"" << color << "\"><title>"
        << Fixed(lo + (hi - lo) * b / bins, 2) << "&#8211;" << Fixed(lo + (hi - lo) * (b + 1) / bins, 2) << " s: "
        << counts[static_cast<size_t>(b)] << "</title></rect>";
  }
  for (int k = 0; k <= 4; ++k) {
    const double x = left + plot_w * k / 4.0;
    svg << "<text x=\"" << Fixed(x, 1) << "\" y=\"" << height - 8 << "\" class=\"tick\" text-anchor=\"middle\">"
        << Fixed(lo + (hi - lo) * k / 4.0, 1) << "&nbsp;s</text>";
  }
  if (!values.empty()) {
    double mean = 0.0;
    for (const double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    const double x = left + plot_w * std::clamp((mean - lo) / (hi - lo), 0.0, 1.0);
    svg << "<line x1=\"" << Fixed(x, 1) << "\" y1=\"" << top - 4 << "\" x2=\"" << Fixed(x, 1) << "\" y2=\"" << y_bottom
        << "\" class=\"mean\"/><text x=\"" << Fixed(x, 1) << "\" y=\"" << top - 8
        << "\" class=\"tick\" text-anchor=\"middle\">mean "
        << Fixed(mean, 2) << "&nbsp;s</text>";
  }
  svg << "<line x1=\"" << left << "\" y1=\"" << y_bottom << "\" x2=\"" << left + plot_w << "\" y2=\"" << y_bottom
      << "\" class=\"axis\"/></svg>";
  return svg.str();
}

std::string Legend(const std::vector<ReportRun>& runs) {
  if (runs.size() < 2) return "";
  std::ostringstream html;
  html << "<p class=\"legend\">";
  for (size_t i = 0; i < runs.size(); ++i) {
    html << "<span><span class=\"swatch\" style=\"background:" << Color(i) << "\"></span>"
         << Escape(runs[i].summary.policy) << "</span>";
  }
  html << "</p>";
  return html.str();
}

// ----------------------------------------------------------------------------- page sections

const char* kCss = R"CSS(
:root { --ink: #1f2933; --muted: #5f6b7a; --line: #d9dee5; --bg: #f4f6f8; --card: #ffffff; }
* { box-sizing: border-box; }
body { margin: 0; background: var(--bg); color: var(--ink);
       font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", "Liberation Sans", sans-serif; }
header { background: #1f2a3a; color: #fff; padding: 22px 32px; }
header h1 { margin: 0 0 6px; font-size: 24px; font-weight: 600; }
header p { margin: 2px 0; color: #c9d3df; }
header p code { color: #fff; background: rgba(255,255,255,0.1); padding: 1px 6px; border-radius: 4px; word-break: break-all; }
main { max-width: 1200px; margin: 0 auto; padding: 20px 24px 40px; }
section { background: var(--card); border: 1px solid var(--line); border-radius: 8px; padding: 16px 22px 18px; margin: 0 0 18px; }
h2 { margin: 0 0 12px; font-size: 18px; font-weight: 600; }
table { border-collapse: collapse; font-variant-numeric: tabular-nums; }
th, td { padding: 6px 14px; border-bottom: 1px solid var(--line); text-align: right; vertical-align: top; }
th:first-child, td:first-child { text-align: left; }
thead th { border-bottom: 2px solid var(--ink); }
td.big { font-size: 20px; font-weight: 600; }
td .sub, .note, .empty { color: var(--muted); font-size: 13px; }
table.list td, table.list th { text-align: left; font-size: 13px; }
.legend span { margin-right: 18px; }
.swatch { display: inline-block; width: 12px; height: 12px; border-radius: 2px; margin-right: 6px; vertical-align: -1px; }
svg.chart { display: block; max-width: 100%; height: auto; margin: 6px 0; }
svg .grid { stroke: #e6e9ee; stroke-width: 1; }
svg .axis { stroke: #8a94a3; stroke-width: 1; }
svg .mean { stroke: #1f2933; stroke-width: 1.5; stroke-dasharray: 4 3; }
svg text { font-size: 12px; fill: var(--ink); }
svg .tick { fill: var(--muted); font-size: 11px; }
svg .value { font-size: 12px; }
h3 { margin: 14px 0 2px; font-size: 14px; font-weight: 600; }
.diagram { max-width: 100%; height: auto; border: 1px solid var(--line); border-radius: 4px; background: #fff; }
.gallery { display: grid; grid-template-columns: repeat(auto-fill, minmax(260px, 1fr)); gap: 14px; }
figure { margin: 0; border: 1px solid var(--line); border-radius: 6px; overflow: hidden; background: #fafbfc; }
figure img { display: block; width: 100%; height: auto; image-rendering: pixelated; }
figcaption { padding: 8px 10px; font-size: 13px; }
figcaption code, p code, td code { font-size: 12px; background: #eef1f5; padding: 1px 5px; border-radius: 4px; }
.ok { color: #1e7b34; font-weight: 600; }
.fail { color: #b42323; font-weight: 600; }
footer { text-align: center; color: var(--muted); font-size: 12px; padding: 0 0 24px; }
)CSS";

std::string HeadlineTable(const std::vector<ReportRun>& runs) {
  std::ostringstream html;
  html << "<table class=\"metrics\"><thead><tr><th>Metric</th>";
  for (size_t i = 0; i < runs.size(); ++i) {
    html << "<th><span class=\"swatch\" style=\"background:" << Color(i) << "\"></span>"
         << Escape(runs[i].summary.policy) << "</th>";
  }
  html << "</tr></thead><tbody>";
  auto row = [&](const std::string& name, const std::function<std::string(const PickSummary&)>& cell) {
    html << "<tr><td>" << name << "</td>";
    for (const auto& run : runs) html << "<td>" << cell(run.summary) << "</td>";
    html << "</tr>";
  };
  row("Pick success rate", [](const PickSummary& s) {
    return "<span class=\"big\">" + Percent(s.success_rate) + "</span><br><span class=\"sub\">95&nbsp;% CI " +
           Fixed(100.0 * s.success_rate_ci95_lo, 1) + "&#8211;" + Fixed(100.0 * s.success_rate_ci95_hi, 1) +
           "&nbsp;%</span>";
  });
  row("Trials (successes)", [](const PickSummary& s) {
    return std::to_string(s.trials) + " (" + std::to_string(s.successes) + ")";
  });
  row("MPPH (mean picks per hour)", [](const PickSummary& s) { return "<span class=\"big\">" + Fixed(s.mpph, 1) + "</span>"; });
  row("MTBF (successful picks per failure)", [](const PickSummary& s) {
    return s.mtbf_censored ? "&#8805;&nbsp;" + Fixed(s.mtbf_picks, 1) + " <span class=\"sub\">(no failure)</span>"
                           : Fixed(s.mtbf_picks, 1);
  });
  row("MTTR (mean cycle time of a failure)",
      [](const PickSummary& s) { return s.mttr_s ? Fixed(*s.mttr_s, 2) + "&nbsp;s" : std::string("&#8211;"); });
  row("Mean cycle time", [](const PickSummary& s) { return Fixed(s.mean_cycle_time_s, 2) + "&nbsp;s"; });
  row("Cycle time p50 / p90", [](const PickSummary& s) {
    return Fixed(s.cycle_time_p50_s, 2) + " / " + Fixed(s.cycle_time_p90_s, 2) + "&nbsp;s";
  });
  row("Seed", [](const PickSummary& s) { return std::to_string(s.seed); });
  row("Version", [](const PickSummary& s) { return Escape(s.version); });
  html << "</tbody></table><p class=\"note\">Success rate with its 95&nbsp;% Wilson score interval. MPPH = 3600 "
          "&#215; successes / total simulated cycle time. MTBF = successful picks per failure (&#8805; when no "
          "trial failed). MTTR = mean simulated time a failed trial cost.</p>";
  return html.str();
}

std::string ComparisonSection(const std::vector<PolicyComparison>& comparisons) {
  if (comparisons.empty()) return "";
  std::ostringstream html;
  html << "<section id=\"comparison\"><h2>Paired comparison</h2><table class=\"metrics\"><thead><tr><th>Policies</th>"
          "<th>Paired trials</th><th>Only the first succeeded</th><th>Only the second</th><th>Difference (95&nbsp;% CI)"
          "</th><th>McNemar p</th></tr></thead><tbody>";
  for (const PolicyComparison& c : comparisons) {
    html << "<tr><td>" << Escape(c.a) << " vs " << Escape(c.b) << "</td><td>" << c.paired_trials << "</td><td>"
         << c.only_a << "</td><td>" << c.only_b << "</td><td><span class=\"" << (c.a_better() ? "ok" : "") << "\">"
         << (c.difference >= 0.0 ? "+" : "") << Fixed(100.0 * c.difference, 1) << " points</span><br><span class=\"sub\">"
         << Fixed(100.0 * c.difference_ci95.lo, 1) << " to " << Fixed(100.0 * c.difference_ci95.hi, 1)
         << "</span></td><td>" << (c.p_value < 0.001 ? std::string("&lt; 0.001") : Fixed(c.p_value, 3)) << "</td></tr>";
  }
  html << "</tbody></table><p class=\"note\">Every policy ran the same trials (same bins, touches and sensor "
          "noise), so they are compared trial by trial: only the trials where exactly one of the two succeeded "
          "tell them apart. Difference in success rate with its Agresti&#8211;Min interval; two-sided exact "
          "McNemar test (below 0.05: a real difference, in green where the first is ahead).</p></section>";
  return html.str();
}

std::string PerPartSection(const std::vector<ReportRun>& runs) {
  std::set<std::string> parts;
  for (const auto& run : runs)
    for (const auto& [part, stats] : run.summary.per_part) parts.insert(part);
  const std::vector<std::string> categories(parts.begin(), parts.end());
  std::vector<Series> series;
  for (size_t i = 0; i < runs.size(); ++i) {
    Series s{runs[i].summary.policy, Color(i), {}, {}};
    for (const auto& part : categories) {
      const auto it = runs[i].summary.per_part.find(part);
      if (it == runs[i].summary.per_part.end()) {
        s.values.emplace_back();
        s.texts.emplace_back();
      } else {
        s.values.emplace_back(it->second.success_rate);
        s.texts.push_back(Percent(it->second.success_rate) + " (" + std::to_string(it->second.successes) + "/" +
                          std::to_string(it->second.trials) + ")");
      }
    }
    series.push_back(std::move(s));
  }
  std::vector<std::string> labels;
  for (const auto& part : categories) labels.push_back(PartName(part));
  std::ostringstream html;
  html << "<section id=\"per-part\"><h2>Pick success by part</h2>" << Legend(runs)
       << HorizontalBars(labels, series, 1.0, [](double v) { return Fixed(100.0 * v, 0) + "&nbsp;%"; },
                         "pick success rate by part");
  html << "</section>";
  return html.str();
}

std::string CountSection(const std::string& id, const std::string& title, const std::vector<ReportRun>& runs,
                         const std::function<const std::map<std::string, std::int64_t>&(const PickSummary&)>& counts,
                         const std::function<std::string(const PickSummary&, const std::string&, std::int64_t)>& text,
                         const std::string& empty_text) {
  std::set<std::string> keys;
  double max_count = 0.0;
  for (const auto& run : runs) {
    for (const auto& [key, count] : counts(run.summary)) {
      keys.insert(key);
      max_count = std::max(max_count, static_cast<double>(count));
    }
  }
  std::ostringstream html;
  html << "<section id=\"" << id << "\"><h2>" << title << "</h2>";
  if (keys.empty()) {
    html << "<p class=\"empty\">" << empty_text << "</p></section>";
    return html.str();
  }
  // Most frequent first (over all runs), so the chart reads like a Pareto chart.
  std::vector<std::string> categories(keys.begin(), keys.end());
  auto total = [&](const std::string& key) {
    std::int64_t sum = 0;
    for (const auto& run : runs) {
      const auto& map = counts(run.summary);
      if (const auto it = map.find(key); it != map.end()) sum += it->second;
    }
    return sum;
  };
  std::stable_sort(categories.begin(), categories.end(),
                   [&](const std::string& a, const std::string& b) { return total(a) > total(b); });
  std::vector<Series> series;
  for (size_t i = 0; i < runs.size(); ++i) {
    Series s{runs[i].summary.policy, Color(i), {}, {}};
    const auto& map = counts(runs[i].summary);
    for (const auto& key : categories) {
      const auto it = map.find(key);
      const std::int64_t count = it == map.end() ? 0 : it->second;
      s.values.emplace_back(static_cast<double>(count));
      s.texts.push_back(text(runs[i].summary, key, count));
    }
    series.push_back(std::move(s));
  }
  const double step = std::max(1.0, std::ceil(max_count / 4.0));
  html << Legend(runs)
       << HorizontalBars(categories, series, 4.0 * step, [](double v) { return Fixed(v, 0); }, title) << "</section>";
  return html.str();
}

std::string CycleTimeSection(const std::vector<ReportRun>& runs) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  size_t most = 0;
  for (const auto& run : runs) {
    most = std::max(most, run.records.size());
    for (const auto& r : run.records) {
      lo = any ? std::min(lo, r.cycle_time_s) : r.cycle_time_s;
      hi = any ? std::max(hi, r.cycle_time_s) : r.cycle_time_s;
      any = true;
    }
  }
  std::ostringstream html;
  html << "<section id=\"cycle-time\"><h2>Cycle time</h2>";
  if (!any) {
    html << "<p class=\"empty\">No trial records.</p></section>";
    return html.str();
  }
  // Shared bins so the policies' histograms compare directly.
  lo = std::floor(lo * 10.0) / 10.0;
  hi = std::max(lo + 0.1, std::ceil(hi * 10.0) / 10.0);
  const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(most)))), 5, 30);
  for (size_t i = 0; i < runs.size(); ++i) {
    std::vector<double> times;
    for (const auto& r : runs[i].records) times.push_back(r.cycle_time_s);
    html << "<h3><span class=\"swatch\" style=\"background:" << Color(i) << "\"></span>"
         << Escape(runs[i].summary.policy) << " <span class=\"note\">(" << times.size() << " trials)</span></h3>"
         << Histogram(times, lo, hi, bins, Color(i), "cycle time histogram of " + runs[i].summary.policy);
  }
  html << "</section>";
  return html.str();
}

std::string DiagramSection(const std::string& svg) {
  if (svg.empty()) return "";
  if (svg.find("<svg") == std::string::npos) {
    throw std::invalid_argument("RenderPickReport: diagram_svg holds no <svg> element (starts with \"" +
                                svg.substr(0, std::min<size_t>(svg.size(), 40)) + "\")");
  }
  // As an image rather than inline markup: Graphviz's ids and styles cannot clash with the page,
  // anything scripted in it cannot run, and it stays a standalone SVG (XML prolog, namespaces).
  return "<section id=\"diagram\"><h2>Pick diagram</h2><img class=\"diagram\" alt=\"the pick diagram\" "
         "src=\"data:image/svg+xml;base64," +
         Base64(svg) + "\"></section>";
}

std::string GallerySection(const std::vector<ReportImage>& images, const std::vector<ReportRun>& runs) {
  if (images.empty()) return "";
  std::map<std::string, const PickSummary*> by_policy;
  for (const auto& run : runs) by_policy.emplace(run.summary.policy, &run.summary);
  std::ostringstream html;
  html << "<section id=\"gallery\"><h2>Sampled trials</h2><p class=\"note\">Depth (near = warm, holes black); white "
          "cross: where the operator touched; magenta: the chosen grasp (circle: suction, bar: jaw); border: "
          "outcome.</p><div class=\"gallery\">";
  for (const ReportImage& image : images) {
    const std::string bytes = ReadBytes(image.png);
    if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
      throw std::runtime_error("report: " + image.png.string() + " is not a PNG file");
    }
    html << "<figure><img alt=\"trial " << image.trial << "\" src=\"data:image/png;base64," << Base64(bytes)
         << "\"><figcaption><b>" << Escape(image.policy) << " trial " << image.trial << "</b> &#183; "
         << Escape(PartName(image.part)) << " &#183; " << Escape(image.gripper) << " &#183; "
         << (image.success ? "<span class=\"ok\">success</span>"
                           : "<span class=\"fail\">" + Escape(image.cause) + "</span>");
    if (const auto it = by_policy.find(image.policy); it != by_policy.end()) {
      html << "<br><code>" << Escape(Replay(*it->second, image.trial)) << "</code>";
    }
    html << "</figcaption></figure>";
  }
  html << "</div></section>";
  return html.str();
}

std::string FailedTrialsSection(const std::vector<ReportRun>& runs) {
  constexpr size_t kMaxRows = 25;
  std::ostringstream html;
  html << "<section id=\"failed\"><h2>Failed trials</h2>";
  bool any = false;
  for (const auto& run : runs) {
    std::vector<const PickTrialRecord*> failed;
    for (const auto& r : run.records)
      if (!r.success) failed.push_back(&r);
    if (failed.empty()) continue;
    any = true;
    std::sort(failed.begin(), failed.end(), [](auto* a, auto* b) { return a->trial < b->trial; });
    html << "<h3>" << Escape(run.summary.policy) << " <span class=\"note\">(" << failed.size() << " failed"
         << (failed.size() > kMaxRows ? ", first " + std::to_string(kMaxRows) + " shown" : std::string()) << ")</span></h3>"
         << "<table class=\"list\"><thead><tr><th>Trial</th><th>Part</th><th>Gripper</th><th>Cause</th>"
            "<th>What happened</th><th>Replay</th></tr></thead><tbody>";
    for (size_t i = 0; i < std::min(kMaxRows, failed.size()); ++i) {
      const auto& r = *failed[i];
      html << "<tr><td>" << r.trial << "</td><td>" << Escape(PartName(r.part)) << "</td><td>" << Escape(r.gripper)
           << "</td><td class=\"fail\">" << Escape(r.cause) << "</td><td>" << Escape(r.message) << "</td><td><code>"
           << Escape(Replay(run.summary, r.trial)) << "</code></td></tr>";
    }
    html << "</tbody></table>";
  }
  if (!any) html << "<p class=\"empty\">No trial failed.</p>";
  html << "</section>";
  return html.str();
}

}  // namespace

ReportImage ReportImageOf(const PickTrialRecord& record, const std::filesystem::path& out_dir) {
  if (record.image.empty()) {
    throw std::invalid_argument("ReportImageOf: trial " + std::to_string(record.trial) + " has no image");
  }
  return ReportImage{out_dir / record.image, record.policy, record.trial, record.part,
                     record.gripper,         record.success, record.cause};
}

std::string RenderPickReport(const ReportInput& input) {
  if (input.runs.empty()) throw std::invalid_argument("RenderPickReport: no runs to report");
  const auto& first = input.runs.front().summary;
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>"
       << Escape(input.title) << "</title><style>" << kCss << "</style></head><body>\n<header><h1>"
       << Escape(input.title) << "</h1><p>";
  for (size_t i = 0; i < input.runs.size(); ++i) {
    const auto& s = input.runs[i].summary;
    html << (i ? " &#183; " : "") << "policy <b>" << Escape(s.policy) << "</b>: " << s.trials << " trials";
  }
  html << " &#183; seed " << first.seed << " &#183; tracepick " << Escape(first.version) << "</p>";
  if (!input.command_line.empty()) html << "<p><code>" << Escape(input.command_line) << "</code></p>";
  html << "</header>\n<main>\n<section id=\"headline\"><h2>Headline</h2>" << HeadlineTable(input.runs)
       << "</section>\n"
       << ComparisonSection(input.comparisons) << "\n"
       << PerPartSection(input.runs) << "\n"
       << CountSection(
              "failures", "Failure causes", input.runs, [](const PickSummary& s) -> const auto& { return s.failures; },
              [](const PickSummary& s, const std::string&, std::int64_t n) {
                return std::to_string(n) + " (" + Percent(s.trials ? static_cast<double>(n) / s.trials : 0.0) +
                       " of trials)";
              },
              "No trial failed.")
       << "\n"
       << CountSection(
              "grippers", "Gripper usage", input.runs, [](const PickSummary& s) -> const auto& { return s.grippers; },
              [](const PickSummary& s, const std::string& gripper, std::int64_t n) {
                const auto it = s.per_gripper.find(gripper);
                return std::to_string(n) +
                       (it == s.per_gripper.end() || n == 0 ? std::string()
                                                            : ", " + Percent(it->second.success_rate) + " success");
              },
              "No trials.")
       << "\n"
       << CycleTimeSection(input.runs) << "\n"
       << DiagramSection(input.diagram_svg) << "\n"
       << GallerySection(input.images, input.runs) << "\n"
       << FailedTrialsSection(input.runs) << "\n"
       << "<section id=\"replay\"><h2>How to replay a trial</h2><p>Every trial is a function of the run's seed and "
          "its index alone: <code>"
       << Escape("tracepick simulate --policy " + first.policy + " --seed " + std::to_string(first.seed) +
                 " --trial I")
       << "</code> replays trial I (add the same <code>--config</code> / <code>--parts</code> as the run).</p>"
          "</section>\n</main><footer>Generated by tracepick "
       << Escape(first.version) << " &#183; self-contained: opens offline</footer></body></html>\n";
  return html.str();
}

void WritePickReport(const std::filesystem::path& path, const ReportInput& input) {
  const std::string html = RenderPickReport(input);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << html;
  out.close();
  if (!out) throw std::runtime_error("cannot write the report " + path.string());
}

// ============================================================================= depth PNG

namespace {

cv::Scalar Bgr(const std::array<int, 3>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

void CheckFinite(const std::optional<Eigen::Vector2d>& pixel, const std::string& name) {
  if (pixel && !pixel->allFinite()) {
    throw std::invalid_argument("WriteAnnotatedDepthPng: " + name + " (" + std::to_string(pixel->x()) + ", " +
                                std::to_string(pixel->y()) + ") is not finite");
  }
}

}  // namespace

void WriteAnnotatedDepthPng(const std::filesystem::path& path, const perception::DepthImage& depth,
                            const DepthAnnotation& a) {
  CheckFinite(a.pen_pixel, "pen_pixel");
  CheckFinite(a.predicted_pixel, "predicted_pixel");
  if (a.jaw_angle && !std::isfinite(*a.jaw_angle)) throw std::invalid_argument("WriteAnnotatedDepthPng: jaw_angle is not finite");
  if (a.jaw_angle && !(a.jaw_width_px > 0.0 && std::isfinite(a.jaw_width_px))) {
    throw std::invalid_argument("WriteAnnotatedDepthPng: a jaw grasp needs jaw_width_px > 0, got " +
                                std::to_string(a.jaw_width_px));
  }
  if (a.scale < 1 || a.scale > 8) {
    throw std::invalid_argument("WriteAnnotatedDepthPng: scale must be in 1..8, got " + std::to_string(a.scale));
  }
  const int w = depth.width(), h = depth.height();
  float near = 0.0f, far = 0.0f;
  bool any = false;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (!depth.IsValid(u, v)) continue;
      const float d = depth(u, v);
      near = any ? std::min(near, d) : d;
      far = any ? std::max(far, d) : d;
      any = true;
    }
  }
  cv::Mat grey(h, w, CV_8UC1), holes(h, w, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (!depth.IsValid(u, v)) {
        grey.at<unsigned char>(v, u) = 0;
        holes.at<unsigned char>(v, u) = 255;
        continue;
      }
      // Near = 255 = the warm end of the colormap.
      const float t = far > near ? (far - depth(u, v)) / (far - near) : 0.5f;
      grey.at<unsigned char>(v, u) = cv::saturate_cast<unsigned char>(t * 255.0f);
    }
  }
  cv::Mat color;
  cv::applyColorMap(grey, color, cv::COLORMAP_TURBO);
  color.setTo(cv::Scalar(0, 0, 0), holes);
  cv::Mat image;
  cv::resize(color, image, {}, a.scale, a.scale, cv::INTER_NEAREST);
  const int W = image.cols, H = image.rows, size = std::min(W, H);
  const double s = a.scale;
  auto at = [&](const Eigen::Vector2d& uv) {
    // OpenCV's convention: pixel (u, v) has its centre at (u, v); after scaling by s it spans
    // [u s - 1/2, u s + s - 1/2), centre u s + (s - 1) / 2.
    return cv::Point2d(uv.x() * s + (s - 1.0) / 2.0, uv.y() * s + (s - 1.0) / 2.0);
  };
  constexpr int kShift = 4;  // sub-pixel drawing
  // Far off-image points (a bad projection) are clamped so the fixed-point conversion cannot overflow.
  const double limit = 4.0 * std::max(W, H);
  auto fixed = [limit](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(std::clamp(p.x, -limit, limit) * (1 << kShift))),
                     static_cast<int>(std::lround(std::clamp(p.y, -limit, limit) * (1 << kShift))));
  };
  const cv::Scalar magenta(255, 0, 255), white(255, 255, 255), dark(20, 20, 20);
  const int thick = std::max(1, static_cast<int>(std::lround(size / 160.0)));
  if (a.predicted_pixel) {
    const cv::Point2d p = at(*a.predicted_pixel);
    if (a.jaw_angle) {
      const cv::Point2d d(std::cos(*a.jaw_angle), std::sin(*a.jaw_angle)), n(-d.y, d.x);
      const double half = 0.5 * a.jaw_width_px * s, finger = std::max(6.0, 0.35 * a.jaw_width_px * s);
      const cv::Point2d e1 = p - d * half, e2 = p + d * half;
      cv::line(image, fixed(e1), fixed(e2), magenta, thick, cv::LINE_AA, kShift);
      for (const cv::Point2d& e : {e1, e2}) {
        cv::line(image, fixed(e - n * (finger / 2)), fixed(e + n * (finger / 2)), magenta, thick + 2, cv::LINE_AA, kShift);
      }
    } else {
      const double radius = std::max(4.0, size * 0.035);
      cv::circle(image, fixed(p), static_cast<int>(std::lround(radius * (1 << kShift))), magenta, thick + 1, cv::LINE_AA,
                 kShift);
    }
  }
  if (a.pen_pixel) {
    const cv::Point2d p = at(*a.pen_pixel);
    const double arm = std::clamp(size * 0.04, 5.0, 30.0);
    // A dark outline under the white cross keeps it visible on the bright end of the colormap.
    for (const auto& [c, t] : {std::pair{dark, thick + 3}, std::pair{white, thick + 1}}) {
      cv::line(image, fixed(p - cv::Point2d(arm, 0)), fixed(p + cv::Point2d(arm, 0)), c, t, cv::LINE_AA, kShift);
      cv::line(image, fixed(p - cv::Point2d(0, arm)), fixed(p + cv::Point2d(0, arm)), c, t, cv::LINE_AA, kShift);
    }
  }
  const cv::Scalar outcome = Bgr(a.success ? kSuccessRgb : kFailureRgb);
  const int border = std::max(3, static_cast<int>(std::lround(size * 0.025)));
  image.rowRange(0, std::min(border, H)).setTo(outcome);
  image.rowRange(std::max(0, H - border), H).setTo(outcome);
  image.colRange(0, std::min(border, W)).setTo(outcome);
  image.colRange(std::max(0, W - border), W).setTo(outcome);
  if (!a.label.empty()) {
    std::string text = a.label;
    for (char& c : text)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    double font = std::clamp(size / 500.0, 0.35, 1.2);
    int baseline = 0;
    cv::Size box = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
    const int room = W - 2 * border - 8;
    if (box.width > room && room > 0) {  // shrink a long label to fit, down to a legible minimum
      font = std::max(0.3, font * room / box.width);
      box = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
    }
    const cv::Point origin(border + 4, border + 4 + box.height);
    cv::rectangle(image, cv::Point(border, border), cv::Point(border + box.width + 8, border + box.height + baseline + 8),
                  outcome, cv::FILLED);
    cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, font, white, 1, cv::LINE_AA);
  }
  std::error_code error;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), error);
  bool written = false;
  try {
    written = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write the depth image " + path.string() + ": " + e.what());
  }
  if (!written) {
    throw std::runtime_error("cannot write the depth image " + path.string() + (error ? ": " + error.message() : ""));
  }
}

}  // namespace tracepick::apps
