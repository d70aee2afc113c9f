#include "dispatcher/report/gantt_svg.h"

#include <gtest/gtest.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <fstream>
#include <functional>
#include <sstream>

#include "planner/errors.h"
#include "sample_runs.h"

namespace fleetplan::dispatcher {
namespace {

namespace pt = boost::property_tree;
using samples::sample_run;
using samples::sample_scenario;

// Parses the SVG (a parse error fails the test: the document must be well-formed XML).
pt::ptree parse(const std::string& svg) {
  std::istringstream in(svg);
  pt::ptree tree;
  pt::read_xml(in, tree);
  return tree;
}

std::string attribute(const pt::ptree& node, const std::string& name) {
  return node.get<std::string>("<xmlattr>." + name, "");
}

// Elements named `tag` anywhere below `tree` whose class list contains every word of `classes`.
std::vector<const pt::ptree*> find_all(const pt::ptree& tree, const std::string& tag,
                                       const std::vector<std::string>& classes) {
  std::vector<const pt::ptree*> found;
  std::function<void(const pt::ptree&)> walk = [&](const pt::ptree& node) {
    for (const auto& [name, child] : node) {
      if (name == "<xmlattr>") continue;
      if (name == tag) {
        const std::string cls = " " + attribute(child, "class") + " ";
        bool all = true;
        for (const auto& c : classes) all = all && cls.find(" " + c + " ") != std::string::npos;
        if (all) found.push_back(&child);
      }
      walk(child);
    }
  };
  walk(tree);
  return found;
}

TEST(GanttSvg, OneChartIsWellFormedWithARowPerRobotAndABarPerSegment) {
  const pt::ptree doc = parse(render_gantt_svg(sample_scenario(), {sample_run("auction")}));
  ASSERT_EQ(doc.count("svg"), 1u);
  const pt::ptree& svg = doc.get_child("svg");
  EXPECT_EQ(attribute(svg, "xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(find_all(svg, "g", {"chart"}).size(), 1u);
  const auto rows = find_all(svg, "g", {"robot-row"});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(attribute(*rows[0], "data-robot"), "mover");
  EXPECT_EQ(attribute(*rows[1], "data-robot"), "arm");
  EXPECT_EQ(find_all(svg, "rect", {"segment", "execute"}).size(), 3u);
  EXPECT_EQ(find_all(svg, "rect", {"segment", "travel"}).size(), 2u);
  EXPECT_EQ(find_all(svg, "rect", {"segment", "wait"}).size(), 1u);
  EXPECT_EQ(find_all(svg, "rect", {"segment", "emergency"}).size(), 2u);
  EXPECT_EQ(find_all(svg, "g", {"release"}).size(), 2u);
  EXPECT_EQ(find_all(svg, "g", {"legend"}).size(), 1u);
  EXPECT_GE(find_all(svg, "line", {"tick"}).size(), 3u);
  // Waiting is hatched, travel is thin, execution is solid: drawn distinctly.
  const auto* wait = find_all(svg, "rect", {"wait"}).front();
  EXPECT_EQ(attribute(*wait, "fill"), "url(#hatch)");
  const auto* travel = find_all(svg, "rect", {"travel"}).front();
  const auto* execute = find_all(svg, "rect", {"execute"}).front();
  EXPECT_LT(std::stod(attribute(*travel, "height")), std::stod(attribute(*execute, "height")));
  // Bars carry their task id: the emergency one is marked.
  std::vector<std::string> labels;
  for (const auto* text : find_all(svg, "text", {"label"})) labels.push_back(text->data());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "1"), labels.end());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "2!"), labels.end());
}

TEST(GanttSvg, BarsAreScaledToTheTimeAxis) {
  const pt::ptree doc = parse(render_gantt_svg(sample_scenario(), {sample_run("auction")}));
  // The pick lasts 3 minutes, the emergency move 1: widths in that ratio.
  double pick = 0, emergency = 0;
  for (const auto* bar : find_all(doc, "rect", {"execute"})) {
    const std::string title = bar->get<std::string>("title");
    const double width = std::stod(attribute(*bar, "width"));
    if (title.find("pick") != std::string::npos) pick = width;
    if (title.find("emergency") != std::string::npos) emergency = width;
  }
  ASSERT_GT(emergency, 0);
  EXPECT_NEAR(pick / emergency, 3.0, 0.01);
}

TEST(GanttSvg, CompareStacksOneTitledChartPerPolicy) {
  const pt::ptree doc =
      parse(render_gantt_svg(sample_scenario(), {sample_run("auction"), sample_run("greedy", 2),
                                                 sample_run("optimal-round")}));
  const auto charts = find_all(doc, "g", {"chart"});
  ASSERT_EQ(charts.size(), 3u);
  EXPECT_EQ(attribute(*charts[0], "data-policy"), "auction");
  EXPECT_EQ(attribute(*charts[2], "data-policy"), "optimal-round");
  EXPECT_EQ(find_all(doc, "text", {"title"}).size(), 3u);
  EXPECT_EQ(charts[1]->get<std::string>("text"), "greedy - sample");
  EXPECT_EQ(find_all(doc, "g", {"robot-row"}).size(), 6u);
  EXPECT_EQ(find_all(doc, "rect", {"segment"}).size(), 18u);
  EXPECT_NE(attribute(*charts[0], "transform"), attribute(*charts[1], "transform"));
}

TEST(GanttSvg, EscapesNames) {
  Scenario s = sample_scenario();
  s.robots[0].name = "a<b&\"c\"";
  SimulationResult run = sample_run("auction");
  for (auto& seg : run.segments) {
    if (seg.robot == "mover") seg.robot = s.robots[0].name;
  }
  const pt::ptree doc = parse(render_gantt_svg(s, {run}));
  const auto rows = find_all(doc, "g", {"robot-row"});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(attribute(*rows[0], "data-robot"), "a<b&\"c\"");
}

TEST(GanttSvg, WritesAFile) {
  const std::string path = ::testing::TempDir() + "/gantt_test.svg";
  write_gantt_svg(path, sample_scenario(), {sample_run("auction")});
  EXPECT_EQ(planner::read_text_file(path),
            render_gantt_svg(sample_scenario(), {sample_run("auction")}));
  EXPECT_THROW(write_gantt_svg("/nonexistent-dir/x.svg", sample_scenario(), {}),
               planner::FileError);
}

}  // namespace
}  // namespace fleetplan::dispatcher
