#include "dispatcher/report/gantt_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/errors.h"

namespace fleetplan::dispatcher {

namespace {

constexpr double kTitleHeight = 24;
constexpr double kAxisHeight = 46;  // ticks, tick labels, release marks and their labels
constexpr double kChartGap = 24;
constexpr double kLegendHeight = 34;
constexpr double kLegendRow = 18;  // the legend's second row (robot faults)
constexpr double kRightMargin = 24;
constexpr const char* kEmergencyColour = "#d62728";
constexpr const char* kFaultColour = "#b00000";

bool is_fleet_event(EventKind kind) {
  return kind == EventKind::kRobotFailed || kind == EventKind::kRobotLeft ||
         kind == EventKind::kRobotRecovered || kind == EventKind::kRobotJoined;
}

// Ten distinct colours (the "category10" palette, minus the emergency red).
constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                                    "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#aec7e8"};

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A tick step of 1, 2 or 5 times a power of ten giving at most about ten ticks.
double tick_step(double span) {
  const double raw = span / 10;
  const double power = std::pow(10, std::floor(std::log10(raw)));
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * power >= raw) return factor * power;
  }
  return 10 * power;
}

std::string number(double value) {
  return fmt::format("{:.2f}", value);
}

class GanttWriter {
 public:
  GanttWriter(const Scenario& scenario, const std::vector<SimulationResult>& runs,
              const GanttOptions& options)
      : scenario_(scenario), runs_(runs), options_(options) {
    for (std::size_t i = 0; i < scenario.tasks.size(); ++i) task_index_[scenario.tasks[i].id] = i;
    for (const Task& t : scenario.tasks) horizon_ = std::max(horizon_, t.release);
    for (const SimulationResult& run : runs) {
      horizon_ = std::max(horizon_, run.metrics.makespan);
      for (const Segment& s : run.segments) horizon_ = std::max(horizon_, s.end);
      for (const TaskOutcome& t : run.tasks) horizon_ = std::max(horizon_, t.release);
    }
    for (const SimulationResult& run : runs) {
      for (const Event& e : run.events) faults_ = faults_ || is_fleet_event(e.kind);
    }
    step_ = tick_step(horizon_);
    horizon_ = std::ceil(horizon_ / step_ - 1e-9) * step_;
    plot_width_ = options.width - options.label_width - kRightMargin;
  }

  std::string render() {
    double y = kLegendHeight + (faults_ ? kLegendRow : 0);
    std::ostringstream charts;
    for (const SimulationResult& run : runs_) {
      charts << chart(run, y);
      y += chart_height(run) + kChartGap;
    }
    std::ostringstream svg;
    svg << fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
        "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"11\">\n",
        number(options_.width), number(y));
    svg << "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
           "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#ffffff\"/>"
           "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#999999\" stroke-width=\"2\"/>"
           "</pattern><pattern id=\"down\" width=\"6\" height=\"6\" "
           "patternUnits=\"userSpaceOnUse\"><rect width=\"6\" height=\"6\" fill=\"#dddddd\"/>"
           "<path d=\"M0 0 L6 6 M6 0 L0 6\" stroke=\"#888888\" stroke-width=\"1\"/>"
           "</pattern></defs>\n";
    svg << fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
                       number(options_.width), number(y));
    svg << legend() << charts.str() << "</svg>\n";
    return svg.str();
  }

 private:
  double x_of(double minute) const {
    return options_.label_width + plot_width_ * (horizon_ > 0 ? minute / horizon_ : 0);
  }

  const char* colour(const std::string& task) const {
    auto it = task_index_.find(task);
    const std::size_t i = it != task_index_.end() ? it->second : std::hash<std::string>{}(task);
    return kPalette[i % std::size(kPalette)];
  }

  // Robots of the scenario in order, then any the run names that the scenario does not.
  std::vector<std::string> robot_rows(const SimulationResult& run) const {
    std::vector<std::string> rows;
    for (const Robot& r : scenario_.robots) rows.push_back(r.name);
    for (const Segment& s : run.segments) {
      if (std::find(rows.begin(), rows.end(), s.robot) == rows.end()) rows.push_back(s.robot);
    }
    return rows;
  }

  double chart_height(const SimulationResult& run) const {
    return kTitleHeight + options_.row_height * robot_rows(run).size() + kAxisHeight;
  }

  std::string legend() const {
    std::ostringstream out;
    double y = 10;
    const double h = options_.bar_height * 0.7;
    double x = options_.label_width;
    out << "<g class=\"legend\">\n";
    auto item = [&](const std::string& swatch, const char* text) {
      out << swatch
          << fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", number(x + 26), number(y + h - 2),
                         text);
      x += 30 + 7.0 * std::string_view(text).size() + 18;
    };
    item(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"22\" height=\"{}\" fill=\"{}\"/>", number(x),
                     number(y), number(h), kPalette[0]),
         "execute (task colour, task id)");
    item(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"22\" height=\"3\" fill=\"{}\"/>", number(x),
                     number(y + h / 2 - 1.5), kPalette[0]),
         "travel");
    item(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"22\" height=\"{}\" fill=\"url(#hatch)\" "
                     "stroke=\"{}\"/>",
                     number(x), number(y), number(h), kPalette[0]),
         "wait");
    item(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"22\" height=\"{}\" fill=\"{}\" "
                     "stroke=\"{}\" stroke-width=\"2\"/>",
                     number(x), number(y), number(h), kPalette[0], kEmergencyColour),
         "emergency (!)");
    item(fmt::format("<path d=\"M{} {} l6 -9 l6 9 z\" fill=\"#333333\"/>", number(x + 5),
                     number(y + h)),
         "task release");
    if (faults_) {  // robot faults, on a second row: only in charts that have some
      x = options_.label_width;
      y += kLegendRow;
      item(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"22\" height=\"{}\" fill=\"url(#down)\"/>",
                       number(x), number(y), number(h)),
           "out of service");
      item(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"22\" height=\"{}\" fill=\"{}\" "
                       "fill-opacity=\"0.35\" stroke=\"{}\" stroke-dasharray=\"3 2\"/>",
                       number(x), number(y), number(h), kPalette[0], kFaultColour),
           "lost work (fault)");
      item(fault_mark(x + 11, y + h / 2, EventKind::kRobotFailed), "robot failed");
    }
    out << "</g>\n";
    return out.str();
  }

  std::string chart(const SimulationResult& run, double top) const {
    std::ostringstream out;
    const auto rows = robot_rows(run);
    out << fmt::format("<g class=\"chart\" data-policy=\"{}\" transform=\"translate(0 {})\">\n",
                       escape(run.policy), number(top));
    out << fmt::format(
        "<text class=\"title\" x=\"{}\" y=\"16\" font-size=\"14\" "
        "font-weight=\"bold\">{} - {}</text>\n",
        number(options_.label_width), escape(run.policy), escape(scenario_.name));
    const double rows_top = kTitleHeight;
    const double axis_y = rows_top + options_.row_height * rows.size();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double y = rows_top + options_.row_height * i;
      out << fmt::format(
          "<g class=\"robot-row\" data-robot=\"{0}\"><rect x=\"{1}\" y=\"{2}\" width=\"{3}\" "
          "height=\"{4}\" fill=\"{5}\"/><text x=\"6\" y=\"{6}\">{0}</text></g>\n",
          escape(rows[i]), number(options_.label_width), number(y), number(plot_width_),
          number(options_.row_height), i % 2 ? "#ffffff" : "#f2f2f2",
          number(y + options_.row_height / 2 + 4));
    }
    out << axis(axis_y, rows_top);
    for (const Segment& s : run.segments) {
      const auto row = std::find(rows.begin(), rows.end(), s.robot) - rows.begin();
      out << segment(s, rows_top + options_.row_height * row);
    }
    for (const Event& e : run.events) {
      if (!is_fleet_event(e.kind)) continue;
      const auto row = std::find(rows.begin(), rows.end(), e.robot) - rows.begin();
      if (row >= static_cast<long>(rows.size())) continue;
      out << fmt::format(
          "<g class=\"fault {}\" data-robot=\"{}\">{}<title>{} {:.2f} min{}</title></g>\n",
          to_string(e.kind), escape(e.robot),
          fault_mark(x_of(e.time), rows_top + options_.row_height * (row + 0.5), e.kind),
          to_string(e.kind), e.time, e.detail.empty() ? "" : ": " + escape(e.detail));
    }
    out << releases(run, axis_y);
    out << "</g>\n";
    return out.str();
  }

  std::string axis(double y, double rows_top) const {
    std::ostringstream out;
    out << fmt::format(
        "<g class=\"axis\"><line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" "
        "stroke=\"#333333\"/>\n",
        number(x_of(0)), number(x_of(horizon_)), number(y));
    for (double t = 0; t <= horizon_ + 1e-9; t += step_) {
      const double x = x_of(t);
      out << fmt::format(
          "<line class=\"grid\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#dddddd\"/>"
          "<line class=\"tick\" x1=\"{0}\" y1=\"{2}\" x2=\"{0}\" y2=\"{3}\" stroke=\"#333333\"/>"
          "<text x=\"{0}\" y=\"{4}\" text-anchor=\"middle\">{5}</text>\n",
          number(x), number(rows_top), number(y), number(y + 4), number(y + 15),
          fmt::format("{:g}", t));
    }
    out << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">minutes</text></g>\n",
                       number(options_.label_width - 14), number(y + 15));
    return out.str();
  }

  // A cross for a failure (red) or a leave (grey), a dot for a recovery or a join.
  static std::string fault_mark(double x, double y, EventKind kind) {
    if (kind == EventKind::kRobotFailed || kind == EventKind::kRobotLeft) {
      return fmt::format(
          "<path d=\"M{0} {1} l8 8 M{2} {1} l-8 8\" stroke=\"{3}\" stroke-width=\"2.5\"/>",
          number(x - 4), number(y - 4), number(x + 4),
          kind == EventKind::kRobotFailed ? kFaultColour : "#555555");
    }
    return fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"#2ca02c\"/>", number(x),
                       number(y));
  }

  std::string segment(const Segment& s, double row_top) const {
    const double x = x_of(s.start);
    const double w = std::max(0.5, x_of(s.end) - x);
    const double bar_top = row_top + (options_.row_height - options_.bar_height) / 2;
    const char* fill = colour(s.task);
    const std::string classes =
        std::string("segment ") + to_string(s.kind) + (s.emergency ? " emergency" : "");
    const std::string stroke =
        s.emergency ? fmt::format(" stroke=\"{}\" stroke-width=\"2\"", kEmergencyColour)
                    : std::string();
    const std::string tooltip = fmt::format("<title>{} task {} {} {:.2f}-{:.2f} min{}</title>",
                                            to_string(s.kind), escape(s.task), escape(s.action),
                                            s.start, s.end, s.emergency ? " (emergency)" : "");
    std::ostringstream out;
    switch (s.kind) {
      case SegmentKind::kDown:
        out << fmt::format(
            "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
            "fill=\"url(#down)\"><title>out of service {:.2f}-{:.2f} min</title></rect>\n",
            classes, number(x), number(bar_top), number(w), number(options_.bar_height), s.start,
            s.end);
        return out.str();
      case SegmentKind::kAborted:
        out << fmt::format(
            "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" "
            "fill-opacity=\"0.35\" stroke=\"{}\" stroke-dasharray=\"3 2\">{}</rect>\n",
            classes, number(x), number(bar_top), number(w), number(options_.bar_height), fill,
            kFaultColour, tooltip);
        return out.str();
      case SegmentKind::kTravel:
        out << fmt::format(
            "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"4\" "
            "fill=\"{}\"{}>{}</rect>\n",
            classes, number(x), number(row_top + options_.row_height / 2 - 2), number(w), fill,
            s.emergency ? fmt::format(" stroke=\"{}\"", kEmergencyColour) : "", tooltip);
        return out.str();
      case SegmentKind::kWait:
        out << fmt::format(
            "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
            "fill=\"url(#hatch)\" stroke=\"{}\">{}</rect>\n",
            classes, number(x), number(bar_top), number(w), number(options_.bar_height),
            s.emergency ? kEmergencyColour : fill, tooltip);
        break;
      case SegmentKind::kExecute:
        out << fmt::format(
            "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
            "fill=\"{}\"{}>{}</rect>\n",
            classes, number(x), number(bar_top), number(w), number(options_.bar_height), fill,
            stroke, tooltip);
        break;
    }
    // The task id on the bar (the paper's figure 5 does the same), when it fits.
    const std::string label = s.task + (s.emergency ? "!" : "");
    if (w >= 7.0 * label.size() + 2) {
      out << fmt::format(
          "<text class=\"label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" "
          "fill=\"{}\">{}</text>\n",
          number(x + w / 2), number(bar_top + options_.bar_height / 2 + 4),
          s.kind == SegmentKind::kExecute ? "#ffffff" : "#000000", escape(label));
    }
    return out.str();
  }

  std::string releases(const SimulationResult& run, double axis_y) const {
    std::ostringstream out;
    // Tasks released at the same minute stack their labels.
    std::map<double, int> at_time;
    for (const TaskOutcome& t : run.tasks) {
      const int level = at_time[t.release]++;
      const double x = x_of(t.release);
      out << fmt::format(
          "<g class=\"release\" data-task=\"{0}\"><path d=\"M{1} {2} l-4 7 l8 0 z\" fill=\"{3}\"/>"
          "<text x=\"{4}\" y=\"{5}\" font-size=\"9\">{0}</text>"
          "<title>task {0} released at {6:.2f} min</title></g>\n",
          escape(t.id), number(x), number(axis_y + 18), t.emergency ? kEmergencyColour : "#333333",
          number(x + 5), number(axis_y + 26 + 9 * level), t.release);
    }
    return out.str();
  }

  const Scenario& scenario_;
  const std::vector<SimulationResult>& runs_;
  GanttOptions options_;
  std::map<std::string, std::size_t> task_index_;
  bool faults_ = false;  // any run has fleet events: the legend explains their marks
  double horizon_ = 1;
  double step_ = 1;
  double plot_width_ = 0;
};

}  // namespace

std::string render_gantt_svg(const Scenario& scenario, const std::vector<SimulationResult>& runs,
                             const GanttOptions& options) {
  return GanttWriter(scenario, runs, options).render();
}

void write_gantt_svg(const std::string& path, const Scenario& scenario,
                     const std::vector<SimulationResult>& runs, const GanttOptions& options) {
  std::ofstream out(path);
  if (!out) throw planner::FileError({path, 0, 0, ""}, "cannot write the Gantt chart to " + path);
  out << render_gantt_svg(scenario, runs, options);
  if (!out) throw planner::FileError({path, 0, 0, ""}, "cannot write the Gantt chart to " + path);
}

}  // namespace fleetplan::dispatcher
