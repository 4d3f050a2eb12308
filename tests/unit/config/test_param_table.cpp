// The declaration tables: every key `ddsbot params` lists is accepted at its
// default and rejected just outside its range, every time is bounded, and the
// parameter reference in docs/configuration.md is the tables' own rendering.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_config/param_reference.hpp"
#include "ddsbot_config/tables.hpp"
#include "robot_text.hpp"

namespace {

namespace cfg = ddsbot::config;
namespace fs = std::filesystem;

// The last service is where services[] keys are tried, so the clock stays.
// The optional true_motors are given whole, so that each of their keys is
// tried with the others present.
const char* const kGraph = R"(robot: robot.yaml
plant:
  true_motors:
    left: { gain_rad_per_v_s: 2.0, sigma_per_s: 5.0 }
    right: { gain_rad_per_v_s: 2.0, sigma_per_s: 5.0 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: extra, executable: ddsbot-odometry }
)";

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

// Sets `path` ("plant.noise.power", "services[].backoff_s",
// "motors.<wheel>.sigma_per_s") to `value` in `root`, in the last item of a
// list (a new one, of a kind that uses the key, if the list is empty), and
// returns the path as the loader names it ("services[1].backoff_s").
std::string set_at(YAML::Node root, const cfg::ParamDoc& doc, const YAML::Node& value) {
  const std::vector<std::string> parts = split(doc.path);
  YAML::Node node = root;
  std::string concrete;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    std::string part = parts[i];
    if (part == "<wheel>") part = "left";
    const bool list = part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0;
    if (list) part.erase(part.size() - 2);
    concrete += (concrete.empty() ? "" : ".") + part;
    // reset() rebinds a Node; operator= would overwrite the node it refers to.
    if (!list) {
      node.reset(node[part]);
      continue;
    }
    if (!node[part] || node[part].size() == 0) {
      YAML::Node item;
      if (!doc.applies_to.empty()) item[doc.kind_key] = doc.applies_to.front();
      node[part].push_back(item);
    }
    const std::size_t last = node[part].size() - 1;
    concrete += "[" + std::to_string(last) + "]";
    node.reset(node[part][last]);
  }
  node[parts.back()] = value;
  return concrete + (concrete.empty() ? "" : ".") + parts.back();
}

class ParamTableTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("ddsbot_params_" +
            std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Loads the base graph with one key set; the errors, or none.
  std::vector<cfg::ConfigError> load_with(const std::string& group_file, const cfg::ParamDoc& doc,
                                          const YAML::Node& value) {
    YAML::Node graph = YAML::Load(kGraph);
    YAML::Node robot = YAML::Load(std::string(ddsbot::testing::kRobotYaml) +
                                  ddsbot::testing::kRobotHardwareYaml);
    concrete_path_ = set_at(group_file == "robot" ? robot : graph, doc, value);
    write("robot.yaml", robot);
    write("graph.yaml", graph);
    try {
      cfg::load_config((dir_ / "graph.yaml").string());
    } catch (const cfg::ConfigErrors& e) {
      return e.errors();
    }
    return {};
  }

  void write(const std::string& name, const YAML::Node& node) {
    YAML::Emitter out;
    out << node;
    std::ofstream(dir_ / name) << out.c_str() << "\n";
  }

  fs::path dir_;
  std::string concrete_path_;  // where the last load_with() put its value
};

std::string file_of(const cfg::ParamGroup& group) {
  return group.title == "Robot file" ? "robot" : "graph";
}

// A value inside the range, for keys without a default.
YAML::Node inside(const cfg::ParamDoc& doc) {
  if (!doc.required) return YAML::Load(doc.default_text);
  const cfg::Range& r = *doc.bounds;
  return YAML::Node(r.high ? *r.high : *r.low + 1.0);
}

// Just outside a bound: the bound itself when it is open, else one step past it.
double past(double bound, bool inclusive, bool integral, double direction) {
  if (!inclusive) return bound;
  if (integral) return bound + direction;
  return bound + direction * std::max(std::fabs(bound) * 1e-9, 1e-12);
}

std::string text_of(double v, bool integral) {
  if (integral) {
    // INT64_MAX + 1 does not fit a double exactly; spell it out.
    if (v > 9.2e18) return "9223372036854775808";
    return std::to_string(static_cast<long long>(v));
  }
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

TEST_F(ParamTableTest, EveryKeyIsAcceptedAtItsDefault) {
  std::size_t checked = 0;
  for (const cfg::ParamGroup& group : cfg::param_reference()) {
    for (const cfg::ParamDoc& doc : group.params) {
      if (doc.path == "robot" || doc.path == "services") continue;  // the base sets them
      if (doc.required && !doc.bounds) continue;      // a required string: the base has one
      if (doc.default_text.front() == '(') continue;  // "(every mode)": the key left out
      const auto errors = load_with(file_of(group), doc, inside(doc));
      EXPECT_TRUE(errors.empty()) << doc.path << ": "
                                  << (errors.empty() ? "" : errors[0].to_string());
      ++checked;
    }
  }
  EXPECT_GT(checked, 40u);
}

TEST_F(ParamTableTest, EveryBoundIsEnforcedJustOutsideIt) {
  std::size_t checked = 0;
  for (const cfg::ParamGroup& group : cfg::param_reference()) {
    for (const cfg::ParamDoc& doc : group.params) {
      if (!doc.bounds) continue;
      const cfg::Range& r = *doc.bounds;
      std::vector<double> outside;
      if (r.low) outside.push_back(past(*r.low, r.low_inclusive, doc.integral, -1.0));
      if (r.high) outside.push_back(past(*r.high, r.high_inclusive, doc.integral, +1.0));
      for (double v : outside) {
        const std::string text = text_of(v, doc.integral);
        const auto errors = load_with(file_of(group), doc, YAML::Node(text));
        ASSERT_EQ(errors.size(), 1u) << doc.path << " = " << text;
        EXPECT_EQ(errors[0].key_path, concrete_path_) << text;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 60u);
}

TEST(ParamTable, EveryTimeAndDurationHasAnUpperBound) {
  for (const cfg::ParamGroup& group : cfg::param_reference()) {
    for (const cfg::ParamDoc& doc : group.params) {
      if (doc.unit != "s") continue;
      ASSERT_TRUE(doc.bounds && doc.bounds->high) << doc.path << " has no upper bound";
      // Far below int64 nanoseconds (9.2e9 s), so no time can overflow a stamp.
      EXPECT_LE(*doc.bounds->high, 1e7) << doc.path;
    }
  }
}

TEST(ParamTable, EveryKeyHasTypeAndDescription) {
  for (const cfg::ParamGroup& group : cfg::param_reference()) {
    for (const cfg::ParamDoc& doc : group.params) {
      EXPECT_FALSE(doc.type.empty()) << doc.path;
      EXPECT_FALSE(doc.description.empty()) << doc.path;
      EXPECT_TRUE(doc.required || !doc.default_text.empty()) << doc.path;
    }
  }
}

TEST(ParamTable, TheDocumentedReferenceIsTheTablesOwn) {
  std::ifstream in(std::string(DDSBOT_SOURCE_DIR) + "/docs/configuration.md");
  std::stringstream page;
  page << in.rdbuf();
  const std::string text = page.str();
  const std::string begin = "<!-- params:begin (ddsbot params --markdown) -->\n";
  const std::string end = "<!-- params:end -->";
  const auto from = text.find(begin);
  const auto to = text.find(end);
  ASSERT_NE(from, std::string::npos) << "docs/configuration.md has no parameter section";
  ASSERT_NE(to, std::string::npos);
  const std::string section = text.substr(from + begin.size(), to - from - begin.size());
  EXPECT_EQ(section, cfg::render_reference_markdown(cfg::param_reference()))
      << "docs/configuration.md's parameter reference is out of date: regenerate it with "
         "./scripts/update-docs-params.sh";
}

}  // namespace
