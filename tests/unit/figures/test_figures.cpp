// The figures from synthetic recordings: each PNG is decoded (libpng) and must
// have its size and not be blank; the GIF must be an animation; the HTML must
// carry its data and reach for nothing on the network.
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ddsbot_core/side.hpp"
#include "ddsbot_figures/envelope.hpp"
#include "ddsbot_figures/gnuplot.hpp"
#include "ddsbot_figures/plot.hpp"
#include "ddsbot_recording_files/columns.hpp"
#include "ddsbot_recording_files/recording.hpp"

namespace {

namespace fs = std::filesystem;
namespace col = ddsbot::recording::column;
namespace plot = ddsbot::plot;
using ddsbot::core::Side;
using ddsbot::recording::Recording;

constexpr double kDt = 0.01;  // 100 Hz, as the robot's sample period
constexpr double kPi = 3.14159265358979323846;
constexpr double kCountsPerRad = 3200 / (2 * kPi);
constexpr double kWheelRadius = 0.035;
constexpr double kWheelBase = 0.20;

// One wheel: omega(s)/V(s) = K*sigma/(s + sigma) stepped exactly over a tick,
// measured by encoder counts (quantised, hence noisy, as the course warns).
struct Wheel {
  double gain;
  double sigma;
  double omega = 0;
  double angle = 0;
  long counts = 0;
  double step(double volts) {  // the measured velocity over the tick
    const double decay = std::exp(-sigma * kDt);
    const double target = gain * volts;
    angle += target * kDt + (omega - target) * (1 - decay) / sigma;
    omega = target + (omega - target) * decay;
    const long now = static_cast<long>(std::floor(angle * kCountsPerRad));
    const double measured = static_cast<double>(now - counts) / kCountsPerRad / kDt;
    counts = now;
    return measured;
  }
};

std::vector<double> times(std::size_t rows) {
  std::vector<double> t(rows);
  for (std::size_t i = 0; i < rows; ++i) t[i] = static_cast<double>(i) * kDt;
  return t;
}

// Course §3.3: 0 V, 3 V from 1 s to 3 s, 0 V again; the model's response beside it.
Recording open_loop_run(std::size_t rows) {
  Recording r;
  const std::vector<double> t = times(rows);
  r.add(col::kTime, t);
  for (const Side side : ddsbot::core::kSides) {
    Wheel wheel{side == Side::left ? 2.2 : 2.0, 5.0};
    Wheel model = wheel;
    std::vector<double> volts(rows), measured(rows), simulated(rows);
    for (std::size_t i = 0; i < rows; ++i) {
      volts[i] = (t[i] >= 1.0 && t[i] < 3.0) ? 3.0 : 0.0;
      measured[i] = wheel.step(volts[i]);
      model.step(volts[i]);
      simulated[i] = model.omega;
    }
    r.add(col::wheel(side, col::kVoltage), volts);
    r.add(col::wheel(side, col::kVelocity), measured);
    r.add(col::wheel(side, col::kModelVelocity), simulated);
  }
  return r;
}

// The default scenario's shape: a 1 rad/s step at 1 s, then straight, an arc
// and a spin in place, under P control (Kp = 2 V·s/rad), with odometry from
// the counts and ground truth from the exact angles.
Recording scenario_run(std::size_t rows, bool with_truth = true) {
  const std::vector<double> t = times(rows);
  const auto setpoint = [](Side side, double time) {
    const bool left = side == Side::left;
    if (time < 1) return 0.0;
    if (time < 6) return 1.0;
    if (time < 8) return 2.0;
    if (time < 11) return left ? 1.0 : 2.5;
    return left ? -1.5 : 1.5;
  };
  const double kp = 2.0;
  ddsbot::core::PerWheel<Wheel> wheels{{Wheel{2.2, 5}, Wheel{2.1, 5}}};
  ddsbot::core::PerWheel<double> predicted{{0.0, 0.0}};
  ddsbot::core::PerWheel<double> measured{{0.0, 0.0}};
  ddsbot::core::PerWheel<long> last_counts{{0, 0}};
  ddsbot::core::PerWheel<std::vector<double>> sp, meas, pred, cmd, volts;
  std::vector<double> ox(rows), oy(rows), ophi(rows), tx(rows), ty(rows), tphi(rows);
  double x = 0, y = 0, phi = 0, gx = 0, gy = 0, gphi = 0;
  ddsbot::core::PerWheel<double> last_angle{{0.0, 0.0}};
  for (std::size_t i = 0; i < rows; ++i) {
    ddsbot::core::PerWheel<double> dd{}, dg{};
    for (const Side side : ddsbot::core::kSides) {
      const double s = setpoint(side, t[i]);
      const double u = std::clamp(kp * (s - measured[side]), -7.8, 7.8);
      const double applied = 7.8 * std::round(255 * u / 7.8) / 255;
      Wheel& w = wheels[side];
      measured[side] = w.step(applied);
      // The closed loop's first-order model, without quantisation.
      const double k = w.gain * kp;
      predicted[side] += kDt * w.sigma * (k * s - (1 + k) * predicted[side]);
      sp[side].push_back(s);
      meas[side].push_back(measured[side]);
      pred[side].push_back(predicted[side]);
      cmd[side].push_back(u);
      volts[side].push_back(applied);
      dd[side] = static_cast<double>(w.counts - last_counts[side]) / kCountsPerRad * kWheelRadius;
      last_counts[side] = w.counts;
      dg[side] = (w.angle - last_angle[side]) * kWheelRadius;
      last_angle[side] = w.angle;
    }
    x += std::cos(phi) * (dd[Side::left] + dd[Side::right]) / 2;
    y += std::sin(phi) * (dd[Side::left] + dd[Side::right]) / 2;
    phi += (dd[Side::right] - dd[Side::left]) / kWheelBase;
    // The truth's wheel base is 2 % wider than the odometry believes: a visible drift.
    gx += std::cos(gphi) * (dg[Side::left] + dg[Side::right]) / 2;
    gy += std::sin(gphi) * (dg[Side::left] + dg[Side::right]) / 2;
    gphi += (dg[Side::right] - dg[Side::left]) / (kWheelBase * 1.02);
    ox[i] = x;
    oy[i] = y;
    ophi[i] = phi;
    tx[i] = with_truth ? gx : NAN;
    ty[i] = with_truth ? gy : NAN;
    tphi[i] = with_truth ? gphi : NAN;
  }
  Recording r;
  r.add(col::kTime, t);
  for (const Side side : ddsbot::core::kSides) {
    r.add(col::wheel(side, col::kVoltage), volts[side]);
    r.add(col::wheel(side, col::kVelocity), meas[side]);
    r.add(col::wheel(side, col::kCommand), cmd[side]);
    r.add(col::wheel(side, col::kSetpoint), sp[side]);
    r.add(col::wheel(side, col::kPredictedVelocity), pred[side]);
  }
  r.add(col::kOdomX, ox);
  r.add(col::kOdomY, oy);
  r.add(col::kOdomPhi, ophi);
  r.add(col::kTruthX, tx);
  r.add(col::kTruthY, ty);
  r.add(col::kTruthPhi, tphi);
  return r;
}

// A circle of radius 0.5 m, once round in the run; the truth's radius 3 % larger.
Recording circle_run(std::size_t rows, bool with_truth) {
  const std::vector<double> t = times(rows);
  const double period = t.back();
  std::vector<double> ox(rows), oy(rows), ophi(rows), tx(rows), ty(rows), tphi(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    const double a = 2 * kPi * t[i] / period;
    ox[i] = 0.5 * std::sin(a);
    oy[i] = 0.5 * (1 - std::cos(a));
    ophi[i] = a;
    tx[i] = with_truth ? 0.515 * std::sin(a) : NAN;
    ty[i] = with_truth ? 0.515 * (1 - std::cos(a)) : NAN;
    tphi[i] = with_truth ? a * 1.01 : NAN;
  }
  Recording r;
  r.add(col::kTime, t);
  r.add(col::kOdomX, ox);
  r.add(col::kOdomY, oy);
  r.add(col::kOdomPhi, ophi);
  r.add(col::kTruthX, tx);
  r.add(col::kTruthY, ty);
  r.add(col::kTruthPhi, tphi);
  return r;
}

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> pixels;  // RGBA
};

Image decode_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    throw std::runtime_error(path + ": " + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.resize(static_cast<std::size_t>(png.width) * png.height);
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
    throw std::runtime_error(path + ": " + png.message);
  }
  return image;
}

// Decodes, has the size asked for, and is a drawing: many colours
// (anti-aliased lines and text) and a good share of non-background pixels.
void expect_figure_png(const std::string& path, int width, int height) {
  SCOPED_TRACE(path);
  Image image;
  ASSERT_NO_THROW(image = decode_png(path));
  EXPECT_EQ(image.width, width);
  EXPECT_EQ(image.height, height);
  std::map<std::uint32_t, std::size_t> histogram;
  for (const std::uint32_t p : image.pixels) ++histogram[p];
  const auto background =
      std::max_element(histogram.begin(), histogram.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  const double drawn =
      1.0 - static_cast<double>(background->second) / static_cast<double>(image.pixels.size());
  EXPECT_GT(histogram.size(), 50u) << "too few colours for a plot";
  EXPECT_GT(drawn, 0.02) << "almost nothing drawn";
  EXPECT_EQ(background->first, 0xffffffffu) << "the background is not white";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void expect_svg(const std::string& path) {
  const std::string svg = slurp(path);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << path;
  EXPECT_NE(svg.find("<svg"), std::string::npos) << path;
  EXPECT_NE(svg.find("</svg>"), std::string::npos) << path;
}

struct Gif {
  int width = 0;
  int height = 0;
  int images = 0;    // image descriptors
  int controls = 0;  // graphic control extensions (one per frame's delay)
  bool trailer = false;
};

// Walks the GIF's blocks (GIF89a: header, screen descriptor, colour table,
// then extensions and images, each's data in length-prefixed sub-blocks).
Gif parse_gif(const std::string& bytes) {
  Gif gif;
  if (bytes.size() < 13 || bytes.compare(0, 6, "GIF89a") != 0) {
    throw std::runtime_error("not GIF89a");
  }
  const auto byte = [&](std::size_t i) {
    if (i >= bytes.size()) throw std::runtime_error("truncated GIF");
    return static_cast<unsigned char>(bytes[i]);
  };
  gif.width = byte(6) | byte(7) << 8;
  gif.height = byte(8) | byte(9) << 8;
  std::size_t at = 13;
  if (byte(10) & 0x80) at += 3u * (1u << ((byte(10) & 7) + 1));
  const auto skip_sub_blocks = [&] {
    while (const unsigned char n = byte(at)) at += 1u + n;
    ++at;
  };
  for (;;) {
    const unsigned char kind = byte(at++);
    if (kind == 0x3b) {
      gif.trailer = true;
      break;
    }
    if (kind == 0x21) {
      if (byte(at) == 0xf9) ++gif.controls;
      ++at;
      skip_sub_blocks();
    } else if (kind == 0x2c) {
      ++gif.images;
      const unsigned char flags = byte(at + 8);
      at += 9;
      if (flags & 0x80) at += 3u * (1u << ((flags & 7) + 1));
      ++at;  // LZW minimum code size
      skip_sub_blocks();
    } else {
      throw std::runtime_error("bad GIF block " + std::to_string(kind));
    }
  }
  return gif;
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

double seconds_of(const std::function<void()>& job) {
  const auto start = std::chrono::steady_clock::now();
  job();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "ddsbot-plot-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    // DDSBOT_PLOT_KEEP=1 keeps the figures to look at.
    if (std::getenv("DDSBOT_PLOT_KEEP") != nullptr) {
      std::printf("figures kept in %s\n", dir_.c_str());
      return;
    }
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string file(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string dir_;
};

TEST(PlotQuote, EscapesQuotesAndControlCharacters) {
  EXPECT_EQ(plot::quote("plain"), "'plain'");
  EXPECT_EQ(plot::quote("it's"), "'it''s'");
  EXPECT_EQ(plot::quote("a\nb\tc"), "'a b c'");
  EXPECT_EQ(plot::quote("back\\slash \"dq\" @macro"), "'back\\slash \"dq\" @macro'");
  EXPECT_EQ(plot::number(NAN), "NaN");
  EXPECT_EQ(plot::number(0.25), "0.25");
}

TEST_F(PlotTest, OpenLoopFigureHasBothFormatsAndNothingElse) {
  const auto files = plot::open_loop(open_loop_run(400), dir_);
  ASSERT_EQ(files, (std::vector<std::string>{file("open_loop.png"), file("open_loop.svg")}));
  expect_figure_png(files[0], 1000, 700);
  expect_svg(files[1]);
  EXPECT_EQ(listing(dir_), (std::vector<std::string>{"open_loop.png", "open_loop.svg"}));
}

TEST_F(PlotTest, SizeIsConfigurableAndSvgOptional) {
  plot::Options options;
  options.time_size = {640, 480};
  options.svg = false;
  const auto files = plot::open_loop(open_loop_run(400), dir_, options);
  ASSERT_EQ(files, (std::vector<std::string>{file("open_loop.png")}));
  expect_figure_png(files[0], 640, 480);
}

TEST_F(PlotTest, TitlesWithQuotesBackslashesAndMacrosAreDrawnAsText) {
  plot::Options options;
  options.subtitle = "K = 2.2 rad/(V·s), σ = 5 1/s — 'single' \"double\" \\ @GPVAL_PWD $data\n";
  options.svg = false;
  const auto files = plot::open_loop(open_loop_run(300), dir_, options);
  expect_figure_png(files.at(0), 1000, 700);
}

TEST_F(PlotTest, OpenLoopWithOneWheelOnly) {
  // The course's stepData.mat: only `data`, the left wheel, and no model.
  const Recording full = open_loop_run(300);
  Recording r;
  r.add(col::kTime, full.at(col::kTime));
  r.add(col::wheel(Side::left, col::kVoltage), full.at(col::wheel(Side::left, col::kVoltage)));
  r.add(col::wheel(Side::left, col::kVelocity), full.at(col::wheel(Side::left, col::kVelocity)));
  const auto files = plot::open_loop(r, dir_);
  expect_figure_png(files.at(0), 1000, 700);
}

TEST_F(PlotTest, ClosedLoopFigure) {
  const auto files = plot::closed_loop(scenario_run(1400), dir_);
  ASSERT_EQ(files, (std::vector<std::string>{file("closed_loop.png"), file("closed_loop.svg")}));
  expect_figure_png(files[0], 1000, 700);
  expect_svg(files[1]);
}

TEST(PlotEnvelope, KeepsEverySeriesExtremesPerPixelColumn) {
  // 10^6 rows of two series: a slow sine with one-row spikes in it, and a
  // square wave. 1000 columns: at most 2 + 2*2 rows per column.
  const std::size_t n = 1'000'000;
  std::vector<double> t(n), a(n), b(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 0.001 * static_cast<double>(i);
    a[i] = std::sin(t[i] / 50.0);
    b[i] = (i / 7000) % 2 == 0 ? 1.0 : -1.0;
  }
  a[123'457] = 50.0;   // a spike of one row
  a[876'543] = -40.0;  // and one down
  b[500'000] = std::nan("");
  const std::vector<std::size_t> rows = plot::envelope_rows(t, {&a, &b}, 1000);
  EXPECT_LE(rows.size(), 1000u * 6u);
  EXPECT_GE(rows.size(), 1000u * 2u);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  EXPECT_EQ(std::adjacent_find(rows.begin(), rows.end()), rows.end()) << "a row twice";
  EXPECT_EQ(rows.front(), 0u);
  EXPECT_EQ(rows.back(), n - 1);
  const auto kept = [&](std::size_t row) {
    return std::binary_search(rows.begin(), rows.end(), row);
  };
  EXPECT_TRUE(kept(123'457));
  EXPECT_TRUE(kept(876'543));
  // Per column, each series' min and max over the column are in the rows:
  // the drawn line covers the same range as all the data.
  for (std::size_t column = 0; column < 1000; ++column) {
    const std::size_t begin = column * 1000;
    const std::size_t end = begin + 1000;
    for (const std::vector<double>* series : {&a, &b}) {
      double low = INFINITY, high = -INFINITY, kept_low = INFINITY, kept_high = -INFINITY;
      for (std::size_t i = begin; i < end; ++i) {
        if (std::isnan((*series)[i])) continue;
        low = std::min(low, (*series)[i]);
        high = std::max(high, (*series)[i]);
        if (kept(i)) {
          kept_low = std::min(kept_low, (*series)[i]);
          kept_high = std::max(kept_high, (*series)[i]);
        }
      }
      ASSERT_EQ(kept_low, low) << "column " << column;
      ASSERT_EQ(kept_high, high) << "column " << column;
    }
  }
  // Short series are drawn whole.
  const std::vector<double> few{0.0, 1.0, 2.0};
  EXPECT_EQ(plot::envelope_rows(few, {&few}, 1000), (std::vector<std::size_t>{0, 1, 2}));
}

TEST_F(PlotTest, AMillionRowsPlotAsTheFigureCanShowThem) {
  // Once 192 s and a 42 MB SVG. The SVG's size now follows the figure's
  // width, not the recording's length.
  const Recording run = scenario_run(1'000'000);
  const auto files = plot::closed_loop(run, dir_);
  expect_figure_png(files.at(0), 1000, 700);
  EXPECT_LT(fs::file_size(files.at(1)), 4'000'000u);
}

TEST_F(PlotTest, PathWithTruth) {
  const auto files = plot::path(circle_run(1400, true), dir_);
  ASSERT_EQ(files, (std::vector<std::string>{file("path.png"), file("path.svg")}));
  expect_figure_png(files[0], 1000, 800);
  expect_svg(files[1]);
  EXPECT_NE(slurp(files[1]).find("<text>ground truth</text>"), std::string::npos);
}

TEST_F(PlotTest, PathWithoutTruthLeavesItOut) {
  const auto files = plot::path(circle_run(1400, false), dir_);
  expect_figure_png(files.at(0), 1000, 800);
  const std::string svg = slurp(files.at(1));
  EXPECT_EQ(svg.find("<text>ground truth</text>"), std::string::npos);  // no key entry
  EXPECT_NE(svg.find("(no ground truth)"), std::string::npos);          // the title says so
}

TEST_F(PlotTest, GifIsAnAnimationOfAtMostTheFrameCap) {
  const std::string gif_path = plot::path_animation_gif(scenario_run(1400), dir_);
  ASSERT_EQ(gif_path, file("path.gif"));
  const Gif gif = parse_gif(slurp(gif_path));
  EXPECT_EQ(gif.width, 800);
  EXPECT_EQ(gif.height, 700);
  EXPECT_TRUE(gif.trailer);
  EXPECT_EQ(gif.images, 150);
  EXPECT_GE(gif.controls, 150);
  EXPECT_EQ(listing(dir_), (std::vector<std::string>{"path.gif"}));
}

TEST_F(PlotTest, ShortRunGetsFewerFramesAndProgressOnlyWhenSlow) {
  plot::Options options;
  options.gif_fps = 10;
  std::ostringstream progress;
  options.progress = &progress;
  const Gif gif = parse_gif(slurp(plot::path_animation_gif(circle_run(200, true), dir_, options)));
  EXPECT_EQ(gif.images, 21);      // 1.99 s at 10 fps, both ends included
  EXPECT_EQ(progress.str(), "");  // far under a second
}

TEST_F(PlotTest, HtmlIsSelfContainedAndCarriesTheData) {
  const Recording run = scenario_run(1400);
  const std::string html_path = plot::path_animation_html(run, dir_);
  ASSERT_EQ(html_path, file("path.html"));
  const std::string html = slurp(html_path);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("<canvas"), std::string::npos);
  EXPECT_NE(html.find("\"odometry\":{\"t\":[0,0.01,"), std::string::npos);
  EXPECT_NE(html.find("\"truth\":{\"t\":[0,0.01,"), std::string::npos);
  char last_x[32];
  std::snprintf(last_x, sizeof last_x, "%.6g]", run.at(col::kOdomX).back());
  EXPECT_NE(html.find(last_x), std::string::npos) << "the last odometry x " << last_x;
  EXPECT_NE(html.find("\"wheel_base\":0.2"), std::string::npos);
  EXPECT_EQ(html.find('@'), std::string::npos) << "a template key left unfilled";
}

TEST_F(PlotTest, HtmlDecimatesLongRunsAndWithoutTruthSaysSo) {
  plot::Options options;
  options.html_max_samples = 100;
  const std::string html = slurp(plot::path_animation_html(circle_run(1400, false), dir_, options));
  EXPECT_NE(html.find("\"truth\":null"), std::string::npos);
  const std::size_t t_start = html.find("\"t\":[");
  const std::size_t t_end = html.find(']', t_start);
  ASSERT_NE(t_start, std::string::npos);
  const std::string t = html.substr(t_start, t_end - t_start);
  EXPECT_LE(std::count(t.begin(), t.end(), ','), 100);
  EXPECT_NE(t.find("13.99"), std::string::npos) << "the last sample is kept";
}

TEST(PlotDecide, OpenLoopRunGetsTheOpenLoopFigureOnly) {
  const plot::Figures f = plot::supported_figures(open_loop_run(300));
  EXPECT_TRUE(f.open_loop);
  EXPECT_FALSE(f.closed_loop);
  EXPECT_FALSE(f.path);
}

TEST(PlotDecide, ScenarioGetsClosedLoopAndPath) {
  const plot::Figures f = plot::supported_figures(scenario_run(300));
  EXPECT_FALSE(f.open_loop);
  EXPECT_TRUE(f.closed_loop);
  EXPECT_TRUE(f.path);
}

TEST(PlotDecide, NothingToDrawWithoutTheColumns) {
  Recording r;
  r.add(col::kTime, times(10));
  r.add(col::wheel(Side::left, col::kVelocity), std::vector<double>(10, 0.0));
  r.add(col::wheel(Side::left, col::kVoltage), std::vector<double>(10, 3.0));   // never changes
  r.add(col::wheel(Side::left, col::kSetpoint), std::vector<double>(10, NAN));  // not recorded
  r.add(col::kOdomX, std::vector<double>(10, NAN));
  r.add(col::kOdomY, std::vector<double>(10, NAN));
  const plot::Figures f = plot::supported_figures(r);
  EXPECT_FALSE(f.open_loop);
  EXPECT_FALSE(f.closed_loop);
  EXPECT_FALSE(f.path);
  EXPECT_FALSE(plot::supported_figures(Recording{}).path);
}

TEST_F(PlotTest, WriteFiguresMakesWhatTheDataSupportsAndTimesEach) {
  // A 14 s run at 100 Hz, as the default scenario: 1400 rows.
  const Recording run = scenario_run(1400);
  const Recording step = open_loop_run(1400);
  std::vector<std::string> files;
  std::map<std::string, double> took;
  took["open_loop"] = seconds_of([&] { files = plot::open_loop(step, dir_); });
  took["closed_loop"] = seconds_of([&] { plot::closed_loop(run, dir_); });
  took["path"] = seconds_of([&] { plot::path(run, dir_); });
  took["path.gif"] = seconds_of([&] { plot::path_animation_gif(run, dir_); });
  took["path.html"] = seconds_of([&] { plot::path_animation_html(run, dir_); });
  for (const auto& [name, s] : took) {
    std::printf("  %-12s %6.3f s (1400 rows)\n", name.c_str(), s);
    RecordProperty(name + "_ms", static_cast<int>(s * 1000));
  }
  const std::string out = file("all");
  files = plot::write_figures(run, out);
  const std::vector<std::string> expected = {"closed_loop.png", "closed_loop.svg", "path.png",
                                             "path.svg",        "path.gif",        "path.html"};
  ASSERT_EQ(files.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(files[i], (fs::path(out) / expected[i]).string());
    EXPECT_TRUE(fs::is_regular_file(files[i])) << files[i];
  }
  expect_figure_png(files[0], 1000, 700);
  expect_figure_png(files[2], 1000, 800);
}

TEST_F(PlotTest, MissingColumnsAreAnInvalidArgumentNamingThem) {
  Recording r;
  r.add(col::kTime, times(10));
  try {
    plot::path(r, dir_);
    FAIL() << "no odometry, no path";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("odom_x_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plot::open_loop(r, dir_), std::invalid_argument);
  EXPECT_THROW(plot::closed_loop(open_loop_run(50), dir_), std::invalid_argument);
  EXPECT_THROW(plot::path_animation_gif(r, dir_), std::invalid_argument);
  EXPECT_THROW(plot::path_animation_html(r, dir_), std::invalid_argument);
}

TEST_F(PlotTest, MissingGnuplotSaysHowToInstallIt) {
  plot::Options options;
  options.gnuplot = "ddsbot-no-such-gnuplot";
  try {
    plot::open_loop(open_loop_run(50), dir_, options);
    FAIL() << "no gnuplot, no figure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found: apt-get install gnuplot-nox"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(plot::path_animation_gif(circle_run(50, true), dir_, options), std::runtime_error);
  EXPECT_TRUE(listing(dir_).empty());
}

TEST_F(PlotTest, FailingGnuplotIsAnErrorWithItsMessageAndLeavesNoFiles) {
  // A stand-in gnuplot that reads a little, complains and exits 3.
  const std::string fake = file("fake-gnuplot");
  {
    std::ofstream script(fake);
    script << "#!/bin/sh\nhead -c 100 >/dev/null\necho 'boom: out of ink' >&2\nexit 3\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  plot::Options options;
  options.gnuplot = fake;
  for (const auto& make : std::vector<std::function<void()>>{
           [&] { plot::closed_loop(scenario_run(1400), file("out"), options); },
           [&] { plot::path_animation_gif(scenario_run(1400), file("out"), options); }}) {
    try {
      make();
      ADD_FAILURE() << "gnuplot failed, the figure did not";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("boom: out of ink"), std::string::npos) << what;
      EXPECT_TRUE(what.find("status 3") != std::string::npos ||
                  what.find("stopped reading") != std::string::npos)
          << what;
    }
  }
  EXPECT_TRUE(listing(file("out")).empty());
}

TEST(PlotGnuplot, ScriptErrorsCarryGnuplotsMessage) {
  try {
    plot::run_gnuplot("test", "set terminal dumb\nplot no_such_function(x)\n");
    FAIL() << "the script is wrong";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("undefined function"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(plot::run_gnuplot("test", "print 1+1\n"));
}

}  // namespace
